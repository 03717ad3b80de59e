littoral_module(app
  SOURCES cli.cpp gl_platform.cpp info_command.cpp plan_command.cpp render_command.cpp
  DEPENDS littoral::core littoral::geo littoral::terrain littoral::output littoral::gl
          littoral::render CLI11::CLI11 OpenImageIO::OpenImageIO)
add_executable(littoral main.cpp)
target_link_libraries(littoral PRIVATE littoral::app)
littoral_apply_warnings(littoral)
