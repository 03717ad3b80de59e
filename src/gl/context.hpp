#pragma once
// One interface for the two ways littoral gets an OpenGL 4.5 core context:
//  - headless EGL (egl_context.cpp): the EGL device platform on a GPU (NVIDIA), Mesa's
//    surfaceless platform otherwise (llvmpipe on any machine, CI included);
//  - a GLFW window (glfw_window.hpp), for flythroughs.
// Rendering always goes to framebuffer objects, so the same passes run on both. Creating a
// context makes it current and routes GL debug output to the log.

#include <memory>
#include <string>

namespace littoral::gl {

class Context {
 public:
  virtual ~Context() = default;
  Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  virtual void make_current() = 0;
  // "egl-device", "egl-surfaceless" or "glfw", with details (EGL vendor, device) where known.
  virtual std::string platform_description() const = 0;
};

enum class HeadlessPlatform {
  kAuto,         // a hardware EGL device if there is one, else Mesa surfaceless, else any device
  kDevice,       // EGL_EXT_platform_device only
  kSurfaceless,  // EGL_MESA_platform_surfaceless only
};

// Throws RuntimeFailure saying what was tried when no OpenGL 4.5 core context can be made.
std::unique_ptr<Context> create_headless_context(HeadlessPlatform platform = HeadlessPlatform::kAuto);

}  // namespace littoral::gl
