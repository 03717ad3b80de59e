cmake_minimum_required(VERSION 3.25)
project(littoral VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Near-shore and open-sea scene renderer for ladar and infrared sensor testing")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(LITTORAL_WITH_GLFW "Build the GLFW window platform (needed for flythroughs)" ON)
option(LITTORAL_WERROR "Treat compiler warnings as errors" OFF)
option(LITTORAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LITTORAL_BUILD_TESTS "Build the test suite" ON)
option(LITTORAL_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(LITTORAL_FUZZ "Build the libFuzzer targets (clang; fuzz/, scripts/fuzz.sh)" OFF)

# Debug sections compressed (zlib) in objects and binaries: uncompressed, the test tree takes
# 2.4 GB and the sanitized one more, and CI builds both on one disk. GDB, addr2line and the
# sanitizers' symbolizer read them.
add_compile_options($<$<CONFIG:Debug,RelWithDebInfo>:-gz>)
add_link_options($<$<CONFIG:Debug,RelWithDebInfo>:-gz>)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake" /usr/share/cmake/geographiclib)
include(LittoralModule)

# Every dependency comes from Debian (deps/debian-packages.txt); nothing is downloaded.
find_package(Threads REQUIRED)
find_package(GDAL 3.6 CONFIG REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# Debian's OpenImageIO config lists /usr/include/opencv4 even when OpenCV is not installed;
# keep only the include directories that exist.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_existing "")
foreach(_dir IN LISTS _oiio_includes)
  if(EXISTS "${_dir}")
    list(APPEND _oiio_existing "${_dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_existing}")
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(tomlplusplus 3.3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
if(LITTORAL_WITH_GLFW)
  find_package(glfw3 3.3 CONFIG REQUIRED)
endif()

add_library(littoral_geographiclib INTERFACE)
target_include_directories(littoral_geographiclib SYSTEM INTERFACE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(littoral_geographiclib INTERFACE ${GeographicLib_LIBRARIES})

# Git, for the commit every output sidecar records (src/core/CMakeLists.txt).
find_package(Git QUIET)
set(LITTORAL_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders")
set(LITTORAL_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_subdirectory(src)
add_subdirectory(data-prep)
if(LITTORAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LITTORAL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(LITTORAL_FUZZ)
  add_subdirectory(fuzz)
endif()
