#include "app/gl_platform.hpp"

#include "core/error.hpp"
#ifdef LITTORAL_WITH_GLFW
#include "gl/glfw_window.hpp"
#endif

namespace littoral::app {

std::unique_ptr<gl::Context> make_context(Platform platform) {
  switch (platform) {
    case Platform::kAuto: return gl::create_headless_context(gl::HeadlessPlatform::kAuto);
    case Platform::kDevice: return gl::create_headless_context(gl::HeadlessPlatform::kDevice);
    case Platform::kSurfaceless:
      return gl::create_headless_context(gl::HeadlessPlatform::kSurfaceless);
    case Platform::kWindow:
#ifdef LITTORAL_WITH_GLFW
      return gl::create_window(64, 64, "littoral", false);
#else
      throw InputError("--platform window: this build has no GLFW (LITTORAL_WITH_GLFW=OFF)");
#endif
  }
  throw InputError("unknown --platform");
}

}  // namespace littoral::app
