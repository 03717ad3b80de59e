// Driver compile logs rewritten to name the shader file, or the file it includes, and that
// file's own line numbers.

#include "gl/detail/shader_log.hpp"

#include <gtest/gtest.h>

namespace littoral::gl::detail {
namespace {

struct LogCase {
  const char* name;
  const char* log;
  int defines_source;
  const char* expected;
};

const LogCase kCases[] = {
    {"mesa", "0:12(5): error: `foo' undeclared\n", -1,
     "terrain.frag:12: error: `foo' undeclared\n"},
    {"nvidia", "0(12) : error C1008: undefined variable \"foo\"\n", -1,
     "terrain.frag:12: error C1008: undefined variable \"foo\"\n"},
    {"mesa_in_include", "1:7(3): error: syntax error\n", 2, "sea.glsl:7: error: syntax error\n"},
    {"nvidia_in_include", "1(7) : error C0000: syntax error\n", -1,
     "sea.glsl:7: error C0000: syntax error\n"},
    {"inside_defines", "2:2(1): error: bad define\n", 2,
     "terrain.frag (injected #define 2): error: bad define\n"},
    {"version_line", "0:1(10): error: GLSL 9.90 is not supported\n", 2,
     "terrain.frag:1: error: GLSL 9.90 is not supported\n"},
    {"unknown_source", "5:3(1): error: odd\n", -1, "terrain.frag (source 5):3: error: odd\n"},
    {"unparsed", "internal compiler error\n", -1, "terrain.frag: internal compiler error\n"},
};

TEST(ShaderLogTest, NamesFileAndLine) {
  for (const LogCase& c : kCases) {
    EXPECT_EQ(annotate_shader_log(c.log, {"terrain.frag", "sea.glsl"}, c.defines_source),
              c.expected)
        << c.name;
  }
}

}  // namespace
}  // namespace littoral::gl::detail
