configure_file(version.hpp.in "${PROJECT_BINARY_DIR}/src/core/version.hpp" @ONLY)
littoral_module(core
  SOURCES closest_match.cpp frame_selection.cpp log.cpp scene_reader.cpp ladar_reader.cpp ocean_reader.cpp boat_reader.cpp detail/toml_reader.cpp plan.cpp
          terrain_cache.cpp
  DEPENDS spdlog::spdlog tomlplusplus::tomlplusplus)
