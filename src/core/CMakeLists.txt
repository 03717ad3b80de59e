configure_file(version.hpp.in "${PROJECT_BINARY_DIR}/src/core/version.hpp" @ONLY)
littoral_module(core
  SOURCES closest_match.cpp frame_selection.cpp image_files.cpp log.cpp
  DEPENDS spdlog::spdlog
  PRIVATE_DEPENDS ${CMAKE_DL_LIBS} Threads::Threads)
# The image module (core/image_files.hpp): OpenImageIO, loaded by the first image read or written.
add_library(littoral_image_files MODULE image_codec_oiio.cpp)
target_include_directories(littoral_image_files PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(littoral_image_files PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(littoral_image_files PROPERTIES CXX_VISIBILITY_PRESET hidden)
littoral_apply_warnings(littoral_image_files)
add_dependencies(littoral_core littoral_image_files)
target_compile_definitions(littoral_core PRIVATE
  LITTORAL_IMAGE_MODULE_PATH="$<TARGET_FILE:littoral_image_files>")
