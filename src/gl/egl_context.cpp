// Headless OpenGL 4.5 core contexts through EGL, without any window system:
//  - EGL_EXT_platform_device: one EGLDevice per GPU (NVIDIA's driver, Mesa's DRM devices);
//  - EGL_MESA_platform_surfaceless: Mesa with no display (llvmpipe when there is no GPU).
// The context is made current with no surface (EGL_KHR_surfaceless_context); rendering goes to
// framebuffer objects.

#include "core/error.hpp"
#include "core/log.hpp"
#include "gl/context.hpp"
#include "gl/debug_output.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace littoral::gl {
namespace {

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t length = std::strlen(name);
  for (const char* at = std::strstr(list, name); at != nullptr; at = std::strstr(at + 1, name)) {
    const bool starts = at == list || at[-1] == ' ';
    const bool ends = at[length] == '\0' || at[length] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

// Mesa hands out one EGLDisplay per platform, and eglTerminate ends every context on it, so
// displays are counted and terminated when their last context goes.
std::map<EGLDisplay, int>& display_users() {
  static std::map<EGLDisplay, int> users;
  return users;
}
std::mutex& display_mutex() {
  static std::mutex mutex;
  return mutex;
}

bool initialise_display(EGLDisplay display, EGLint& major, EGLint& minor) {
  const std::lock_guard lock(display_mutex());
  if (!eglInitialize(display, &major, &minor)) return false;
  ++display_users()[display];
  return true;
}

void release_display(EGLDisplay display) {
  const std::lock_guard lock(display_mutex());
  if (--display_users()[display] == 0) {
    display_users().erase(display);
    eglTerminate(display);
  }
}

struct Candidate {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string description;
};

class EglContext final : public Context {
 public:
  EglContext(EGLDisplay display, EGLContext context, std::string description)
      : display_(display), context_(context), description_(std::move(description)) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    release_display(display_);
  }
  void make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw RuntimeFailure("eglMakeCurrent failed (EGL error " +
                           std::to_string(eglGetError()) + ")");
    }
  }
  std::string platform_description() const override { return description_; }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string description_;
};

// Displays to try, best first.
std::vector<Candidate> candidate_displays(HeadlessPlatform platform) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  std::vector<Candidate> hardware, software, surfaceless;
  if (platform != HeadlessPlatform::kSurfaceless && has_extension(client, "EGL_EXT_platform_device") &&
      has_extension(client, "EGL_EXT_device_enumeration")) {
    EGLint count = 0;
    eglQueryDevicesEXT(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    eglQueryDevicesEXT(count, devices.data(), &count);
    for (EGLint i = 0; i < count; ++i) {
      const char* extensions = eglQueryDeviceStringEXT(devices[static_cast<std::size_t>(i)], EGL_EXTENSIONS);
      const bool is_software = has_extension(extensions, "EGL_MESA_device_software");
      EGLDisplay display =
          eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)], nullptr);
      if (display == EGL_NO_DISPLAY) continue;
      Candidate candidate{display, "egl-device #" + std::to_string(i) +
                                       (is_software ? " (software)" : "")};
      (is_software ? software : hardware).push_back(candidate);
    }
  }
  if (platform != HeadlessPlatform::kDevice && has_extension(client, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY) surfaceless.push_back({display, "egl-surfaceless"});
  }
  std::vector<Candidate> ordered = hardware;
  ordered.insert(ordered.end(), surfaceless.begin(), surfaceless.end());
  ordered.insert(ordered.end(), software.begin(), software.end());
  return ordered;
}

// Creates a 4.5 core context on an initialised display, or returns EGL_NO_CONTEXT.
EGLContext create_core_context(EGLDisplay display, std::string& failure) {
  if (!eglBindAPI(EGL_OPENGL_API)) {
    failure = "no desktop OpenGL API";
    return EGL_NO_CONTEXT;
  }
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
    failure = "no EGL_KHR_surfaceless_context";
    return EGL_NO_CONTEXT;
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                        EGL_PBUFFER_BIT, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display, config_attributes, &config, 1, &count) || count == 0) {
      failure = "no OpenGL-renderable EGL config";
      return EGL_NO_CONTEXT;
    }
  }
  for (const EGLBoolean debug : {EGL_TRUE, EGL_FALSE}) {
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                                 EGL_CONTEXT_MINOR_VERSION, 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_CONTEXT_OPENGL_DEBUG, static_cast<EGLint>(debug),
                                 EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
    if (context != EGL_NO_CONTEXT) return context;
  }
  failure = "no OpenGL 4.5 core context (EGL error " + std::to_string(eglGetError()) + ")";
  return EGL_NO_CONTEXT;
}

}  // namespace

std::unique_ptr<Context> create_headless_context(HeadlessPlatform platform) {
  std::string tried;
  for (const Candidate& candidate : candidate_displays(platform)) {
    EGLint major = 0, minor = 0;
    if (!initialise_display(candidate.display, major, minor)) {
      tried += "; " + candidate.description + ": eglInitialize failed";
      continue;
    }
    std::string failure;
    EGLContext context = create_core_context(candidate.display, failure);
    if (context == EGL_NO_CONTEXT) {
      tried += "; " + candidate.description + ": " + failure;
      release_display(candidate.display);
      continue;
    }
    const char* vendor = eglQueryString(candidate.display, EGL_VENDOR);
    auto result = std::make_unique<EglContext>(
        candidate.display, context,
        candidate.description + ", EGL " + std::to_string(major) + "." + std::to_string(minor) +
            " (" + (vendor ? vendor : "unknown vendor") + ")");
    result->make_current();
    install_debug_output();
    log::debug("headless GL context on {}", result->platform_description());
    return result;
  }
  throw RuntimeFailure("no headless OpenGL 4.5 core context could be created" +
                       (tried.empty() ? std::string(": no EGL device or surfaceless platform")
                                      : tried));
}

}  // namespace littoral::gl
