configure_file(version.hpp.in "${PROJECT_BINARY_DIR}/src/core/version.hpp" @ONLY)
# The commit recorded in outputs, described again at every build: a build after a commit or an
# edit records the tree it was built from, not the one CMake was configured on.
set(LITTORAL_GIT_DESCRIBE_CPP "${PROJECT_BINARY_DIR}/src/core/git_describe.cpp")
add_custom_target(littoral_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${LITTORAL_GIT_DESCRIBE_CPP}
          -DGIT_EXECUTABLE=${GIT_EXECUTABLE} -P ${PROJECT_SOURCE_DIR}/cmake/GitDescribe.cmake
  BYPRODUCTS "${LITTORAL_GIT_DESCRIBE_CPP}"
  COMMENT "Describing the git tree"
  VERBATIM)
littoral_module(core
  SOURCES closest_match.cpp frame_selection.cpp image_files.cpp log.cpp "${LITTORAL_GIT_DESCRIBE_CPP}"
  DEPENDS spdlog::spdlog
  PRIVATE_DEPENDS ${CMAKE_DL_LIBS} Threads::Threads)
add_dependencies(littoral_core littoral_git_describe)
# The image module (core/image_files.hpp): OpenImageIO, loaded by the first image read or written.
add_library(littoral_image_files MODULE image_codec_oiio.cpp)
target_include_directories(littoral_image_files PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(littoral_image_files PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(littoral_image_files PROPERTIES CXX_VISIBILITY_PRESET hidden)
littoral_apply_warnings(littoral_image_files)
add_dependencies(littoral_core littoral_image_files)
target_compile_definitions(littoral_core PRIVATE
  LITTORAL_IMAGE_MODULE_PATH="$<TARGET_FILE:littoral_image_files>")
