#pragma once
// A GLFW window with an OpenGL 4.5 core context: the interactive platform (flythroughs). Built
// only with LITTORAL_WITH_GLFW. Rendering goes to framebuffer objects as headless; the window
// shows a blit of the result.

#include "gl/context.hpp"

#include <memory>
#include <string>

namespace littoral::gl {

class Window : public Context {
 public:
  virtual bool should_close() const = 0;
  virtual void swap_buffers() = 0;
  virtual void poll_events() = 0;
  virtual int framebuffer_width() const = 0;
  virtual int framebuffer_height() const = 0;
};

// Throws RuntimeFailure when there is no display or no OpenGL 4.5 core context.
std::unique_ptr<Window> create_window(int width, int height, const std::string& title,
                                      bool visible = true);

}  // namespace littoral::gl
