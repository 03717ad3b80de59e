littoral_module(package
  SOURCES material_class.cpp manifest.cpp package_reader.cpp
  DEPENDS littoral::core littoral::terrain GDAL::GDAL nlohmann_json::nlohmann_json)
