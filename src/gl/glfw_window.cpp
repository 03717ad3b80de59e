#include "gl/glfw_window.hpp"

#include "core/error.hpp"
#include "core/log.hpp"
#include "gl/debug_output.hpp"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <mutex>
#include <utility>

namespace littoral::gl {
namespace {

std::string last_glfw_error() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

// GLFW's key codes for letters and digits are their ASCII codes; the rest are mapped here.
int key_code(int glfw_key) {
  if (glfw_key == GLFW_KEY_ESCAPE) return kKeyEscape;
  if (glfw_key == GLFW_KEY_LEFT_SHIFT || glfw_key == GLFW_KEY_RIGHT_SHIFT) return kKeyShift;
  if (glfw_key == GLFW_KEY_KP_ADD) return '=';
  if (glfw_key == GLFW_KEY_KP_SUBTRACT) return '-';
  if (glfw_key >= 32 && glfw_key < 127) return glfw_key;
  return -1;
}

int glfw_key(int key) {
  if (key == kKeyEscape) return GLFW_KEY_ESCAPE;
  if (key == kKeyShift) return GLFW_KEY_LEFT_SHIFT;
  return key;
}

class GlfwWindow final : public Window {
 public:
  explicit GlfwWindow(GLFWwindow* window) : window_(window) {
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
      auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
      const int code = key_code(key);
      if (action == GLFW_PRESS && code >= 0) self->presses_.push_back(code);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
      auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
      const glm::dvec2 at(x, y);
      if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && self->has_cursor_) {
        self->drag_ += at - self->cursor_;
      }
      self->cursor_ = at;
      self->has_cursor_ = true;
    });
  }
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
  bool key_held(int key) const override {
    if (key == kKeyShift) {
      return glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
             glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    }
    return glfwGetKey(window_, glfw_key(key)) == GLFW_PRESS;
  }
  std::vector<int> take_key_presses() override { return std::exchange(presses_, {}); }
  glm::dvec2 take_drag() override { return std::exchange(drag_, glm::dvec2(0.0)); }

 private:
  GLFWwindow* window_;
  std::vector<int> presses_;
  glm::dvec2 cursor_{0.0};
  glm::dvec2 drag_{0.0};
  bool has_cursor_ = false;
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
