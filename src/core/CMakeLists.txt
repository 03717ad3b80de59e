configure_file(version.hpp.in "${PROJECT_BINARY_DIR}/src/core/version.hpp" @ONLY)
littoral_module(core
  SOURCES closest_match.cpp frame_selection.cpp log.cpp
  DEPENDS spdlog::spdlog)
