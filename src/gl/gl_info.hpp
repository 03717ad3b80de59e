#pragma once
// What the current OpenGL context is and can do: vendor, renderer, versions and the limits the
// renderer depends on (texture sizes and layers, framebuffer sizes, compute limits).

#include <string>
#include <utility>
#include <vector>

namespace littoral::gl {

struct GlInfo {
  std::string vendor;
  std::string renderer;
  std::string version;
  std::string glsl_version;
  std::vector<std::pair<std::string, std::string>> limits;  // name, value
};

GlInfo query_gl_info();

}  // namespace littoral::gl
