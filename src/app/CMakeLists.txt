littoral_module(app
  SOURCES bench_clipmap.cpp bench_water.cpp bench_support.cpp cli.cpp session.cpp stop_signals.cpp flight_controls.cpp fly_command.cpp fly_log.cpp fly_script.cpp gl_platform.cpp
          info_command.cpp plan_command.cpp points_command.cpp polar.cpp polar_command.cpp prep_command.cpp render_command.cpp
          terrain_package.cpp
  DEPENDS littoral::core littoral::geo littoral::terrain littoral::output littoral::points littoral::scene littoral::world littoral::gl
          littoral::render littoral::dataprep CLI11::CLI11)
# The OpenImageIO version `info` prints is a header's macro; the library itself is loaded only
# by the image module (core/image_files.hpp).
target_include_directories(littoral_app PRIVATE
  $<TARGET_PROPERTY:OpenImageIO::OpenImageIO,INTERFACE_INCLUDE_DIRECTORIES>)
add_executable(littoral main.cpp)
target_link_libraries(littoral PRIVATE littoral::app)
littoral_apply_warnings(littoral)
# GCC 12 reports a false "potential null pointer dereference" inlined from CLI11's own string
# splitting (CLI/StringTools.hpp); the rest of the code keeps the warning.
set_source_files_properties(cli.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
