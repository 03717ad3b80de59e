#pragma once
// Turns a GLSL compiler's info log into messages that name the shader file and line. Drivers
// write "0:12(5): error: ..." (Mesa) or "0(12) : error C1008: ..." (NVIDIA), where 0 is the
// source string and 12 the line within it. The compiled text gives each file (the shader and
// each file it includes) and the injected #define lines their own source string number with
// `#line` (shader_source.hpp), so a driver location S:L is line L of file S, or define L.

#include <string>
#include <vector>

namespace littoral::gl::detail {

// files: by source string number (0: the shader); defines_source: the #define lines' number
// (-1: none injected).
std::string annotate_shader_log(const std::string& log, const std::vector<std::string>& files,
                                int defines_source);

}  // namespace littoral::gl::detail
