// Shader compilation through the driver: errors name the file and the file's own line, also
// after #define lines were injected; the project's shaders all compile and link.

#include "gl/context.hpp"
#include "gl/shader_program.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>

namespace littoral::gl {
namespace {

using ::testing::HasSubstr;

constexpr const char* kBrokenFragment =
    "#version 450 core\n"      // line 1
    "out vec4 colour;\n"       // line 2
    "void main() {\n"          // line 3
    "  colour = vec4(1.0);\n"  // line 4
    "  colour += undeclared;\n"  // line 5
    "}\n";

TEST(ShaderProgramGLTest, CompileErrorNamesFileAndLine) {
  const auto context = create_headless_context();
  for (const std::vector<std::string>& defines :
       {std::vector<std::string>{}, std::vector<std::string>{"A 1", "B 2"}}) {
    try {
      compile_shader(GL_FRAGMENT_SHADER, "shaders/broken.frag", kBrokenFragment, defines);
      FAIL() << "compiled a broken shader";
    } catch (const ShaderError& error) {
      EXPECT_THAT(error.what(), HasSubstr("shaders/broken.frag:5:")) << error.what();
    }
  }
}

TEST(ShaderProgramGLTest, MissingVersionLineAndMissingFile) {
  const auto context = create_headless_context();
  EXPECT_THROW(compile_shader(GL_VERTEX_SHADER, "x.vert", "void main() {}\n"), ShaderError);
  const std::array<ShaderStage, 1> missing{ShaderStage{GL_VERTEX_SHADER, "no_such.vert"}};
  try {
    build_program(missing);
    FAIL();
  } catch (const ShaderError& error) {
    EXPECT_THAT(error.what(), HasSubstr("no_such.vert"));
  }
}

TEST(ShaderProgramGLTest, ProjectShadersBuild) {
  const auto context = create_headless_context();
  const std::array<ShaderStage, 2> terrain{ShaderStage{GL_VERTEX_SHADER, "reference_terrain.vert"},
                                           ShaderStage{GL_FRAGMENT_SHADER, "reference_terrain.frag"}};
  EXPECT_TRUE(build_program(terrain));
  EXPECT_TRUE(build_program(terrain, {"WITH_VISUAL 1"}));
  const std::array<ShaderStage, 2> sky{ShaderStage{GL_VERTEX_SHADER, "sky.vert"},
                                       ShaderStage{GL_FRAGMENT_SHADER, "sky.frag"}};
  EXPECT_TRUE(build_program(sky));
}

}  // namespace
}  // namespace littoral::gl
