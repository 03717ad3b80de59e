# littoral_module(NAME SOURCES ... DEPENDS ...)
# One static library per module folder under src/, with src/ as the include root so that
# headers are included as "module/header.hpp". Warnings and sanitizers are applied uniformly.

set(LITTORAL_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
if(LITTORAL_WERROR)
  list(APPEND LITTORAL_WARNING_FLAGS -Werror)
endif()

if(LITTORAL_FUZZ)
  # libFuzzer targets (fuzz/): every library instrumented for coverage, with ASan and UBSan.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LITTORAL_FUZZ needs clang (libFuzzer): configure with the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LITTORAL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

function(littoral_apply_warnings target)
  target_compile_options(${target} PRIVATE ${LITTORAL_WARNING_FLAGS})
endfunction()

function(littoral_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(littoral_${name} STATIC ${ARG_SOURCES})
  add_library(littoral::${name} ALIAS littoral_${name})
  target_include_directories(littoral_${name} PUBLIC "${PROJECT_SOURCE_DIR}/src" "${PROJECT_BINARY_DIR}/src")
  target_link_libraries(littoral_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  littoral_apply_warnings(littoral_${name})
endfunction()
