#include "gl/shader_program.hpp"

#include "core/version.hpp"
#include "gl/detail/shader_log.hpp"
#include "gl/detail/shader_source.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace littoral::gl {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) {
    throw ShaderError("shader file " + path.string() +
                      " cannot be read (set LITTORAL_SHADER_DIR to the shaders/ folder)");
  }
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  if (is_program) {
    glGetProgramInfoLog(object, length, nullptr, log.data());
  } else {
    glGetShaderInfoLog(object, length, nullptr, log.data());
  }
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

}  // namespace

std::filesystem::path shader_directory() {
  if (const char* directory = std::getenv("LITTORAL_SHADER_DIR"); directory && *directory) {
    return directory;
  }
  return kShaderDir;
}

Shader compile_shader(GLenum stage, const std::string& name, const std::string& source,
                      const std::vector<std::string>& defines) {
  const detail::ShaderSource text = detail::assemble_shader_source(
      name, source, defines,
      [](const std::string& include) { return read_text(shader_directory() / include); });
  Shader shader = Shader::create(stage);
  const char* pointer = text.text.c_str();
  glShaderSource(shader.name(), 1, &pointer, nullptr);
  glCompileShader(shader.name());
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader.name(), GL_COMPILE_STATUS, &compiled);
  if (compiled != GL_TRUE) {
    throw ShaderError("GLSL compilation failed:\n" +
                      detail::annotate_shader_log(info_log(shader.name(), false), text.files,
                                                  text.defines_source));
  }
  return shader;
}

Program link_program(std::span<const Shader> shaders, const std::string& name) {
  Program program = Program::create();
  for (const Shader& shader : shaders) glAttachShader(program.name(), shader.name());
  glLinkProgram(program.name());
  for (const Shader& shader : shaders) glDetachShader(program.name(), shader.name());
  GLint linked = GL_FALSE;
  glGetProgramiv(program.name(), GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) {
    throw ShaderError("GLSL program " + name + " failed to link:\n" +
                      info_log(program.name(), true));
  }
  return program;
}

Program build_program(std::span<const ShaderStage> stages,
                      const std::vector<std::string>& defines) {
  std::vector<Shader> shaders;
  std::string name;
  for (const ShaderStage& stage : stages) {
    const std::filesystem::path path = shader_directory() / stage.file;
    shaders.push_back(compile_shader(stage.stage, path.string(), read_text(path), defines));
    name += (name.empty() ? "" : " + ") + stage.file;
  }
  return link_program(shaders, name);
}

}  // namespace littoral::gl
