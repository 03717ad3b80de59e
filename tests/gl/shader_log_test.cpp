// Driver compile logs rewritten to name the shader file and its own line numbers.

#include "gl/detail/shader_log.hpp"

#include <gtest/gtest.h>

namespace littoral::gl::detail {
namespace {

struct LogCase {
  const char* name;
  const char* log;
  int injected_lines;
  const char* expected;
};

const LogCase kCases[] = {
    {"mesa", "0:12(5): error: `foo' undeclared\n", 0, "terrain.frag:12: error: `foo' undeclared\n"},
    {"mesa_after_defines", "0:14(5): error: syntax error\n", 2, "terrain.frag:12: error: syntax error\n"},
    {"nvidia", "0(12) : error C1008: undefined variable \"foo\"\n", 0,
     "terrain.frag:12: error C1008: undefined variable \"foo\"\n"},
    {"inside_defines", "0:3(1): error: bad define\n", 2, "terrain.frag (injected #define 2): error: bad define\n"},
    {"version_line", "0:1(10): error: GLSL 9.90 is not supported\n", 3,
     "terrain.frag:1: error: GLSL 9.90 is not supported\n"},
    {"unparsed", "internal compiler error\n", 0, "terrain.frag: internal compiler error\n"},
};

TEST(ShaderLogTest, NamesFileAndLine) {
  for (const LogCase& c : kCases) {
    EXPECT_EQ(annotate_shader_log(c.log, "terrain.frag", c.injected_lines), c.expected) << c.name;
  }
}

}  // namespace
}  // namespace littoral::gl::detail
