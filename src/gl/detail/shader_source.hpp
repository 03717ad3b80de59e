#pragma once
// The text a GLSL compiler is given for one shader file: its #version line, the #define lines a
// caller asks for, then the file with each `#include "name"` line replaced by that file's text
// (recursively; a cycle, an included #version line or a malformed #include is a ShaderError that
// names the file and line). `#line L S` directives give every file its own source string
// number S, so that the driver's log names each file's own lines (shader_log.hpp); a file with
// neither defines nor includes is passed through unchanged.

#include <functional>
#include <string>
#include <vector>

namespace littoral::gl::detail {

struct ShaderSource {
  std::string text;                // what the driver compiles
  std::vector<std::string> files;  // by source string number: 0 the shader, then its includes
  int defines_source = -1;         // the source string number of the #define lines (-1: none)
};

// read_include(name) returns the text of an included file (names relative to the shader
// directory) or throws.
using IncludeReader = std::function<std::string(const std::string& name)>;

ShaderSource assemble_shader_source(const std::string& file, const std::string& text,
                                    const std::vector<std::string>& defines,
                                    const IncludeReader& read_include);

}  // namespace littoral::gl::detail
