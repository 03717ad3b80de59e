# libFuzzer targets, one per file format littoral reads (docs/reliability.md, "Fuzzing"); built
# by the fuzz preset (clang, every library instrumented) and run by scripts/fuzz.sh.
function(littoral_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/src")
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

littoral_fuzzer(fuzz_scene SOURCES scene_fuzz.cpp DEPENDS littoral::scene)
littoral_fuzzer(fuzz_legend SOURCES legend_fuzz.cpp DEPENDS littoral::dataprep)
littoral_fuzzer(fuzz_materials SOURCES materials_fuzz.cpp DEPENDS littoral::lcc)
littoral_fuzzer(fuzz_atmosphere SOURCES atmosphere_fuzz.cpp DEPENDS littoral::radiometry)
littoral_fuzzer(fuzz_hull SOURCES hull_fuzz.cpp DEPENDS littoral::vessel)
littoral_fuzzer(fuzz_manifest SOURCES manifest_fuzz.cpp DEPENDS littoral::package)
littoral_fuzzer(fuzz_fly_script SOURCES fly_script_fuzz.cpp "${PROJECT_SOURCE_DIR}/src/app/fly_script.cpp"
                DEPENDS littoral::core glm::glm)
add_custom_target(fuzzers DEPENDS fuzz_scene fuzz_legend fuzz_materials fuzz_atmosphere fuzz_hull fuzz_manifest
                                  fuzz_fly_script)
