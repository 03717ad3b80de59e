// The text a shader is compiled from: defines after the #version line, #include lines replaced
// by their files' text, and #line directives that give each file its own source string number
// and its own line numbers.

#include "gl/detail/shader_source.hpp"
#include "gl/shader_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

namespace littoral::gl::detail {
namespace {

using ::testing::HasSubstr;

IncludeReader reader(std::map<std::string, std::string> files) {
  return [files = std::move(files)](const std::string& name) {
    const auto found = files.find(name);
    if (found == files.end()) throw ShaderError("shader file " + name + " cannot be read");
    return found->second;
  };
}

std::string thrown(const std::string& text, const IncludeReader& read) {
  try {
    assemble_shader_source("main.frag", text, {}, read);
  } catch (const ShaderError& error) {
    return error.what();
  }
  return "nothing thrown";
}

TEST(ShaderSourceTest, AFileWithoutDefinesOrIncludesIsUnchanged) {
  const std::string text = "#version 450 core\nvoid main() {}";
  const ShaderSource source = assemble_shader_source("main.frag", text, {}, reader({}));
  EXPECT_EQ(source.text, text);
  EXPECT_EQ(source.files, std::vector<std::string>{"main.frag"});
  EXPECT_EQ(source.defines_source, -1);
}

TEST(ShaderSourceTest, DefinesFollowTheVersionLineUnderTheirOwnSourceNumber) {
  const ShaderSource source = assemble_shader_source("main.frag", "#version 450 core\nint a;\n",
                                                     {"A 1", "B 2"}, reader({}));
  EXPECT_EQ(source.text,
            "#version 450 core\n#line 1 1\n#define A 1\n#define B 2\n#line 2 0\nint a;\n");
  EXPECT_EQ(source.defines_source, 1);
}

TEST(ShaderSourceTest, IncludesAreExpandedWithEachFilesOwnLines) {
  const ShaderSource source = assemble_shader_source(
      "main.frag", "#version 450 core\n#include \"a.glsl\"\nint m;\n", {"X"},
      reader({{"a.glsl", "int a;\n  #  include \"b.glsl\"  \nint a2;\n"}, {"b.glsl", "int b;\n"}}));
  EXPECT_EQ(source.text,
            "#version 450 core\n#line 1 3\n#define X\n#line 2 0\n"
            "#line 1 1\nint a;\n#line 1 2\nint b;\n#line 3 1\nint a2;\n#line 3 0\nint m;\n");
  EXPECT_EQ(source.files, (std::vector<std::string>{"main.frag", "a.glsl", "b.glsl"}));
  EXPECT_EQ(source.defines_source, 3);
}

TEST(ShaderSourceTest, AFileMayBeIncludedTwiceButNotWithinItself) {
  const ShaderSource twice = assemble_shader_source(
      "main.frag", "#version 450 core\n#include \"a.glsl\"\n#include \"a.glsl\"\n", {},
      reader({{"a.glsl", "// a\n"}}));
  EXPECT_EQ(twice.files, (std::vector<std::string>{"main.frag", "a.glsl", "a.glsl"}));
  EXPECT_THAT(
      thrown("#version 450 core\n#include \"a.glsl\"\n",
             reader({{"a.glsl", "\n#include \"b.glsl\"\n"}, {"b.glsl", "#include \"a.glsl\"\n"}})),
      HasSubstr("b.glsl:1: #include \"a.glsl\" includes itself"));
  EXPECT_THAT(thrown("#version 450 core\n#include \"main.frag\"\n", reader({{"main.frag", ""}})),
              HasSubstr("main.frag:2: #include \"main.frag\" includes itself"));
}

TEST(ShaderSourceTest, BadIncludesNameTheFileAndLine) {
  EXPECT_THAT(thrown("#version 450 core\n\n#include <a.glsl>\n", reader({})),
              HasSubstr("main.frag:3: expected #include \"file\""));
  EXPECT_THAT(thrown("#version 450 core\n#include \"\"\n", reader({})),
              HasSubstr("main.frag:2: expected #include \"file\""));
  EXPECT_THAT(thrown("#version 450 core\n#include \"a.glsl\" x\n", reader({})),
              HasSubstr("main.frag:2: expected #include \"file\""));
  EXPECT_THAT(thrown("#version 450 core\n#include \"gone.glsl\"\n", reader({})),
              HasSubstr("gone.glsl cannot be read"));
  EXPECT_THAT(thrown("#version 450 core\n#include \"a.glsl\"\n",
                     reader({{"a.glsl", "#version 450 core\n"}})),
              HasSubstr("main.frag:2: included a.glsl must not have a #version line"));
  EXPECT_THAT(thrown("void main() {}\n", reader({})),
              HasSubstr("main.frag:1: a shader must start with its #version line"));
}

TEST(ShaderSourceTest, IncludesNestNoDeeperThanSixteenFiles) {
  std::map<std::string, std::string> files;
  for (int i = 0; i < 20; ++i) {
    files["f" + std::to_string(i) + ".glsl"] = "#include \"f" + std::to_string(i + 1) + ".glsl\"\n";
  }
  EXPECT_THAT(thrown("#version 450 core\n#include \"f0.glsl\"\n", reader(files)),
              HasSubstr("f15.glsl:1: #include \"f16.glsl\" nests deeper than 16 files"));
}

}  // namespace
}  // namespace littoral::gl::detail
