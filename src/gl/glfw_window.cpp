#include "gl/glfw_window.hpp"

#include "core/error.hpp"
#include "core/log.hpp"
#include "gl/debug_output.hpp"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <mutex>

namespace littoral::gl {
namespace {

std::string last_glfw_error() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

class GlfwWindow final : public Window {
 public:
  explicit GlfwWindow(GLFWwindow* window) : window_(window) {}
  ~GlfwWindow() override { glfwDestroyWindow(window_); }

  void make_current() override { glfwMakeContextCurrent(window_); }
  std::string platform_description() const override {
    return std::string("glfw ") + glfwGetVersionString();
  }
  bool should_close() const override { return glfwWindowShouldClose(window_) != 0; }
  void swap_buffers() override { glfwSwapBuffers(window_); }
  void poll_events() override { glfwPollEvents(); }
  int framebuffer_width() const override {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    return width;
  }
  int framebuffer_height() const override {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    return height;
  }

 private:
  GLFWwindow* window_;
};

}  // namespace

std::unique_ptr<Window> create_window(int width, int height, const std::string& title,
                                      bool visible) {
  static std::once_flag once;
  static bool initialised = false;
  std::call_once(once, [] {
    initialised = glfwInit() == GLFW_TRUE;
    if (initialised) std::atexit(glfwTerminate);
  });
  if (!initialised) {
    throw RuntimeFailure("GLFW cannot start (is there a display? DISPLAY=" +
                         std::string(std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "") +
                         "): " + last_glfw_error());
  }
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window) {
    throw RuntimeFailure("no OpenGL 4.5 core window: " + last_glfw_error());
  }
  auto result = std::make_unique<GlfwWindow>(window);
  result->make_current();
  install_debug_output();
  log::debug("window GL context on {}", result->platform_description());
  return result;
}

}  // namespace littoral::gl
