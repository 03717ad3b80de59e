#include "gl/debug_output.hpp"

#include "core/log.hpp"

#include <epoxy/gl.h>

#include <string_view>

namespace littoral::gl {
namespace {

const char* type_name(GLenum type) {
  switch (type) {
    case GL_DEBUG_TYPE_ERROR: return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "undefined behaviour";
    case GL_DEBUG_TYPE_PORTABILITY: return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE: return "performance";
    default: return "other";
  }
}

void GLAPIENTRY on_message(GLenum /*source*/, GLenum type, GLuint id, GLenum severity,
                           GLsizei length, const GLchar* message, const void* /*user*/) {
  const std::string_view text(message, static_cast<std::size_t>(length));
  if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH) {
    log::error("GL {} {}: {}", type_name(type), id, text);
  } else if (severity == GL_DEBUG_SEVERITY_MEDIUM) {
    log::warn("GL {} {}: {}", type_name(type), id, text);
  } else {
    log::debug("GL {} {}: {}", type_name(type), id, text);
  }
}

}  // namespace

void install_debug_output() {
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // messages arrive on the thread and call that caused them
  glDebugMessageCallback(&on_message, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

}  // namespace littoral::gl
