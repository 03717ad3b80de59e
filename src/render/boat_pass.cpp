#include "render/boat_pass.hpp"

#include "gl/shader_program.hpp"
#include "lcc/material_table.hpp"
#include "render/terrain_pass.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <array>
#include <cstddef>

namespace littoral::render {

BoatPass::BoatPass(const vessel::Fleet& fleet, const geo::SceneFrame& frame, bool with_visual)
    : fleet_(&fleet), frame_(&frame) {
  std::vector<std::string> defines;
  if (with_visual) defines.emplace_back("WITH_VISUAL 1");
  const std::array<gl::ShaderStage, 2> stages{gl::ShaderStage{GL_VERTEX_SHADER, "boat.vert"},
                                              gl::ShaderStage{GL_FRAGMENT_SHADER, "boat.frag"}};
  program_ = gl::build_program(stages, defines);
  const lcc::MaterialTable table = lcc::MaterialTable::builtin();
  const auto hull = package::Material::kVesselHull;
  const lcc::MaterialProperties& paint = table[hull];
  const glm::vec3 albedo(static_cast<float>(paint.albedo[0]), static_cast<float>(paint.albedo[1]),
                         static_cast<float>(paint.albedo[2]));
  glProgramUniform3fv(program_.name(), glGetUniformLocation(program_.name(), "albedo"), 1,
                      glm::value_ptr(albedo));
  glProgramUniform1f(program_.name(), glGetUniformLocation(program_.name(), "material_class"),
                     static_cast<float>(hull));
  vertex_array_ = gl::VertexArray::create();
  const GLuint vao = vertex_array_.name();
  for (const auto& [attribute, offset] : {std::pair<GLuint, GLuint>{0, offsetof(Vertex, position_rel)},
                                          std::pair<GLuint, GLuint>{1, offsetof(Vertex, normal)}}) {
    glEnableVertexArrayAttrib(vao, attribute);
    glVertexArrayAttribFormat(vao, attribute, 3, GL_FLOAT, GL_FALSE, offset);
    glVertexArrayAttribBinding(vao, attribute, 0);
  }
}

// Three vertices a facet with its normal, camera-relative ENU: the scene-frame hull vertices
// placed exactly (local -> ENU in double), then the camera subtracted, then narrowed to float.
void BoatPass::build_vertices(const glm::dvec3& camera_enu) {
  vertices_.clear();
  for (std::size_t b = 0; b < fleet_->size(); ++b) {
    const std::vector<glm::dvec3> local = fleet_->hull_vertices(b);
    std::vector<glm::dvec3> enu;
    enu.reserve(local.size());
    for (const glm::dvec3& v : local) enu.push_back(frame_->local_to_enu({v.x, v.y, v.z}) - camera_enu);
    for (const auto& triangle : fleet_->vessel(b).config().hull.triangles) {
      const glm::dvec3 &a = enu[triangle[0]], &c1 = enu[triangle[1]], &c2 = enu[triangle[2]];
      const glm::dvec3 cross = glm::cross(c1 - a, c2 - a);
      const double area = glm::length(cross);
      if (!(area > 0.0)) continue;  // degenerate facets draw nothing
      const glm::vec3 normal(cross / area);
      for (const glm::dvec3* p : {&a, &c1, &c2}) vertices_.push_back({glm::vec3(*p), normal});
    }
  }
  triangles_ = vertices_.size() / 3;
}

void BoatPass::draw(const SensorView& view, const Lighting& lighting) {
  build_vertices(view.pose.position_enu);
  if (vertices_.empty()) return;
  const std::size_t bytes = vertices_.size() * sizeof(Vertex);
  if (bytes > capacity_) {
    buffer_ = gl::Buffer::create();
    glNamedBufferStorage(buffer_.name(), static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
    capacity_ = bytes;
    glVertexArrayVertexBuffer(vertex_array_.name(), 0, buffer_.name(), 0, sizeof(Vertex));
  }
  glNamedBufferSubData(buffer_.name(), 0, static_cast<GLsizeiptr>(bytes), vertices_.data());
  const GLuint p = program_.name();
  use_view_program(p, view, lighting);
  glBindVertexArray(vertex_array_.name());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
}

}  // namespace littoral::render
