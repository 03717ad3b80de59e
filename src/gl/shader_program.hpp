#pragma once
// GLSL programs from the files in shaders/. Each file starts with its #version line; #define
// lines requested by the caller are injected after it, and `#include "name.glsl"` lines take
// the text of that file of the shader directory (gl/detail/shader_source.hpp). Compile and link
// failures throw ShaderError with the driver's messages rewritten to name the file and line.

#include "gl/objects.hpp"
#include "gl/shader_error.hpp"

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace littoral::gl {

struct ShaderStage {
  GLenum stage;      // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER, ...
  std::string file;  // relative to shader_directory()
};

// $LITTORAL_SHADER_DIR when set, else the shaders/ folder of the source tree.
std::filesystem::path shader_directory();

// `name` names the shader in messages; its #include lines read from shader_directory().
Shader compile_shader(GLenum stage, const std::string& name, const std::string& source,
                      const std::vector<std::string>& defines = {});

Program link_program(std::span<const Shader> shaders, const std::string& name);

Program build_program(std::span<const ShaderStage> stages,
                      const std::vector<std::string>& defines = {});

}  // namespace littoral::gl
