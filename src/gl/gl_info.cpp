#include "gl/gl_info.hpp"

#include <epoxy/gl.h>

#include <array>

namespace littoral::gl {
namespace {

std::string gl_string(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text ? text : "";
}

std::string integer(GLenum name) {
  GLint64 value = 0;
  glGetInteger64v(name, &value);
  return std::to_string(value);
}

std::string indexed_triple(GLenum name) {
  std::array<GLint, 3> values{};
  for (GLuint i = 0; i < 3; ++i) glGetIntegeri_v(name, i, &values[i]);
  return std::to_string(values[0]) + " x " + std::to_string(values[1]) + " x " +
         std::to_string(values[2]);
}

}  // namespace

GlInfo query_gl_info() {
  GlInfo info{gl_string(GL_VENDOR), gl_string(GL_RENDERER), gl_string(GL_VERSION),
              gl_string(GL_SHADING_LANGUAGE_VERSION), {}};
  std::array<GLint, 2> viewport{};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport.data());
  info.limits = {
      {"max texture size", integer(GL_MAX_TEXTURE_SIZE)},
      {"max array texture layers", integer(GL_MAX_ARRAY_TEXTURE_LAYERS)},
      {"max 3D texture size", integer(GL_MAX_3D_TEXTURE_SIZE)},
      {"max renderbuffer size", integer(GL_MAX_RENDERBUFFER_SIZE)},
      {"max framebuffer size", integer(GL_MAX_FRAMEBUFFER_WIDTH) + " x " +
                                   integer(GL_MAX_FRAMEBUFFER_HEIGHT)},
      {"max viewport", std::to_string(viewport[0]) + " x " + std::to_string(viewport[1])},
      {"max colour attachments", integer(GL_MAX_COLOR_ATTACHMENTS)},
      {"max samples", integer(GL_MAX_SAMPLES)},
      {"max texture image units (fragment)", integer(GL_MAX_TEXTURE_IMAGE_UNITS)},
      {"max combined texture image units", integer(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS)},
      {"max vertex attributes", integer(GL_MAX_VERTEX_ATTRIBS)},
      {"max uniform block size (bytes)", integer(GL_MAX_UNIFORM_BLOCK_SIZE)},
      {"max shader storage block size (bytes)", integer(GL_MAX_SHADER_STORAGE_BLOCK_SIZE)},
      {"max compute work group count", indexed_triple(GL_MAX_COMPUTE_WORK_GROUP_COUNT)},
      {"max compute work group size", indexed_triple(GL_MAX_COMPUTE_WORK_GROUP_SIZE)},
      {"max compute work group invocations", integer(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS)},
      {"max elements vertices (hint)", integer(GL_MAX_ELEMENTS_VERTICES)},
      {"max elements indices (hint)", integer(GL_MAX_ELEMENTS_INDICES)},
  };
  return info;
}

}  // namespace littoral::gl
