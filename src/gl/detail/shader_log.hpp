#pragma once
// Turns a GLSL compiler's info log into messages that name the shader file and line. Drivers
// write "0:12(5): error: ..." (Mesa) or "0(12) : error C1008: ..." (NVIDIA), where 0 is the
// source string and 12 the line within it. The program is compiled from one string made of the
// file's #version line, the injected #define lines, then the rest of the file, so a driver line
// L maps back to file line L - defines (or to the injected defines themselves).

#include <string>

namespace littoral::gl::detail {

std::string annotate_shader_log(const std::string& log, const std::string& file,
                                int injected_lines);

}  // namespace littoral::gl::detail
