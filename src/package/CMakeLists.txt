littoral_module(package
  SOURCES file_check.cpp manifest.cpp package_reader.cpp
  DEPENDS littoral::core littoral::terrain littoral::lcc GDAL::GDAL nlohmann_json::nlohmann_json OpenSSL::Crypto)
