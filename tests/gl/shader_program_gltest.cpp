// Shader compilation through the driver: errors name the file and the file's own line, also
// after #define lines were injected; the project's shaders all compile and link.

#include "gl/context.hpp"
#include "gl/shader_program.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_paths.hpp"

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>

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

// An included file's error names that file and its line; an error after the #include names the
// shader's own line (the driver honours the #line directives around the included text).
TEST(ShaderProgramGLTest, ErrorsInAndAfterAnIncludeNameTheirFilesLines) {
  const auto context = create_headless_context();
  const std::filesystem::path directory = test::fresh_output_dir("shader_include");
  std::ofstream(directory / "part.glsl") << "// part\n"
                                            "float part_value() { return 1.0; }\n"
                                            "#ifdef BREAK_PART\n"
                                            "float broken() { return undeclared_part; }\n"
                                            "#endif\n";
  const std::string shader =
      "#version 450 core\n"               // line 1
      "#include \"part.glsl\"\n"          // line 2
      "out vec4 colour;\n"                // line 3
      "void main() {\n"                   // line 4
      "  colour = vec4(part_value());\n"  // line 5
      "#ifdef BREAK_MAIN\n"               // line 6
      "  colour += undeclared_main;\n"    // line 7
      "#endif\n"
      "}\n";
  const char* previous = std::getenv("LITTORAL_SHADER_DIR");
  const std::string restore = previous ? previous : "";
  setenv("LITTORAL_SHADER_DIR", directory.c_str(), 1);
  EXPECT_TRUE(compile_shader(GL_FRAGMENT_SHADER, "main.frag", shader));
  for (const auto& [define, where] :
       {std::pair{"BREAK_PART", "part.glsl:4:"}, std::pair{"BREAK_MAIN", "main.frag:7:"}}) {
    for (const std::vector<std::string>& defines :
         {std::vector<std::string>{define}, std::vector<std::string>{"A 1", define, "B 2"}}) {
      try {
        compile_shader(GL_FRAGMENT_SHADER, "main.frag", shader, defines);
        ADD_FAILURE() << "compiled with " << define;
      } catch (const ShaderError& error) {
        EXPECT_THAT(error.what(), HasSubstr(where)) << error.what();
      }
    }
  }
  setenv("LITTORAL_SHADER_DIR", restore.c_str(), 1);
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
