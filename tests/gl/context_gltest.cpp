// Headless EGL contexts on whatever this machine has (llvmpipe through Mesa's surfaceless
// platform in CI), the GLFW window under a real X server when DISPLAY is set, and GL debug
// output reaching the log.

#include "core/error.hpp"
#include "gl/context.hpp"
#include "gl/gl_info.hpp"
#include "gl/objects.hpp"
#ifdef LITTORAL_WITH_GLFW
#include "gl/glfw_window.hpp"
#endif

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

#include <cstdlib>

namespace littoral::gl {
namespace {

using ::testing::HasSubstr;

void expect_core_45() {
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 45);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
}

TEST(ContextGLTest, HeadlessContextIsOpenGL45Core) {
  const auto context = create_headless_context();
  EXPECT_THAT(context->platform_description(), HasSubstr("egl-"));
  expect_core_45();
  const GlInfo info = query_gl_info();
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_GE(info.limits.size(), 10u);
}

TEST(ContextGLTest, SurfacelessPlatformWhenAskedFor) {
  const auto context = create_headless_context(HeadlessPlatform::kSurfaceless);
  EXPECT_THAT(context->platform_description(), HasSubstr("egl-surfaceless"));
  expect_core_45();
}

TEST(ContextGLTest, ObjectsCreateAndDeleteGlNames) {
  const auto context = create_headless_context();
  GLuint name = 0;
  {
    Buffer buffer = Buffer::create();
    name = buffer.name();
    glNamedBufferData(name, 16, nullptr, GL_STATIC_DRAW);
    EXPECT_TRUE(glIsBuffer(name));
    Buffer moved = std::move(buffer);
    EXPECT_TRUE(glIsBuffer(moved.name()));
  }
  EXPECT_FALSE(glIsBuffer(name));
  Texture texture = Texture::create(GL_TEXTURE_2D);
  EXPECT_TRUE(glIsTexture(texture.name()));
  Sync fence = Sync::fence();
  EXPECT_TRUE(fence);
  EXPECT_NE(glClientWaitSync(fence.get(), GL_SYNC_FLUSH_COMMANDS_BIT, 1'000'000'000),
            static_cast<GLenum>(GL_WAIT_FAILED));
}

TEST(ContextGLTest, DebugOutputGoesToTheLog) {
  auto sink = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(32);
  const auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("capture", sink));
  spdlog::set_level(spdlog::level::debug);
  {
    const auto context = create_headless_context();
    glBindBuffer(0x1234, 0);  // GL_INVALID_ENUM
  }
  spdlog::set_default_logger(previous);
  std::string captured;
  for (const std::string& line : sink->last_formatted()) captured += line;
  EXPECT_THAT(captured, HasSubstr("GL error"));
}

TEST(ContextGLTest, WindowContextUnderX) {
#ifndef LITTORAL_WITH_GLFW
  GTEST_SKIP() << "built without GLFW";
#else
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no X display (CI runs this under Xvfb)";
  const auto window = create_window(64, 48, "littoral test", false);
  EXPECT_THAT(window->platform_description(), HasSubstr("glfw"));
  expect_core_45();
  EXPECT_GT(window->framebuffer_width(), 0);
#endif
}

}  // namespace
}  // namespace littoral::gl
