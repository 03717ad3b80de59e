#pragma once
// A GLFW window with an OpenGL 4.5 core context: the interactive platform (flythroughs). Built
// only with LITTORAL_WITH_GLFW. Rendering goes to framebuffer objects as headless; the window
// shows a blit of the result.

#include "gl/context.hpp"

#include <glm/vec2.hpp>

#include <memory>
#include <string>
#include <vector>

namespace littoral::gl {

// Keys as the window reports them: printable keys by their upper-case ASCII code ('W', '1',
// '=', '-'), and these.
inline constexpr int kKeyEscape = 27;
inline constexpr int kKeyShift = 0x100;

class Window : public Context {
 public:
  virtual bool should_close() const = 0;
  virtual void swap_buffers() = 0;
  virtual void poll_events() = 0;
  virtual int framebuffer_width() const = 0;
  virtual int framebuffer_height() const = 0;
  virtual bool key_held(int key) const = 0;
  // Keys pressed since the last call, in order.
  virtual std::vector<int> take_key_presses() = 0;
  // Cursor travel (pixels, x right, y down) with the left button held, since the last call.
  virtual glm::dvec2 take_drag() = 0;
};

// Throws RuntimeFailure when there is no display or no OpenGL 4.5 core context.
std::unique_ptr<Window> create_window(int width, int height, const std::string& title,
                                      bool visible = true);

}  // namespace littoral::gl
