#include "render/boat_pass.hpp"

#include "gl/shader_program.hpp"
#include "render/view_uniforms.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <tuple>

namespace littoral::render {

BoatPass::BoatPass(const vessel::Fleet& fleet, const vessel::FleetAppearance& appearance,
                   const geo::SceneFrame& frame, bool with_visual)
    : fleet_(&fleet), appearance_(&appearance), frame_(&frame) {
  std::vector<std::string> defines;
  if (with_visual) defines.emplace_back("WITH_VISUAL 1");
  const std::array<gl::ShaderStage, 2> stages{gl::ShaderStage{GL_VERTEX_SHADER, "boat.vert"},
                                              gl::ShaderStage{GL_FRAGMENT_SHADER, "boat.frag"}};
  program_ = gl::build_program(stages, defines);
  vertex_array_ = gl::VertexArray::create();
  const GLuint vao = vertex_array_.name();
  const std::array<std::tuple<GLuint, GLint, GLuint>, 6> attributes{
      {{0, 3, offsetof(Vertex, position_rel)}, {1, 3, offsetof(Vertex, normal)},
       {2, 3, offsetof(Vertex, position_body)}, {3, 3, offsetof(Vertex, albedo)},
       {4, 4, offsetof(Vertex, material)}, {5, 1, offsetof(Vertex, boat)}}};
  for (const auto& [attribute, size, offset] : attributes) {
    glEnableVertexArrayAttrib(vao, attribute);
    glVertexArrayAttribFormat(vao, attribute, size, GL_FLOAT, GL_FALSE, offset);
    glVertexArrayAttribBinding(vao, attribute, 0);
  }
  set_hot_spots();
}

// Every boat's hot spots into the shader's arrays: centre (body frame) and radius, temperature
// and the boat's number.
void BoatPass::set_hot_spots() {
  std::vector<glm::vec4> where, what;
  for (std::size_t b = 0; b < appearance_->boats.size(); ++b) {
    for (const vessel::HotSpot& spot : appearance_->boats[b].hot_spots) {
      where.emplace_back(glm::vec3(spot.centre_body), static_cast<float>(spot.radius_m));
      what.emplace_back(static_cast<float>(spot.temperature_k), static_cast<float>(b), 0.0f, 0.0f);
    }
  }
  const GLuint p = program_.name();
  glProgramUniform1i(p, glGetUniformLocation(p, "hot_spot_count"), static_cast<GLint>(where.size()));
  if (where.empty()) return;
  glProgramUniform4fv(p, glGetUniformLocation(p, "hot_spot_where"), static_cast<GLsizei>(where.size()),
                      glm::value_ptr(where.front()));
  glProgramUniform4fv(p, glGetUniformLocation(p, "hot_spot_what"), static_cast<GLsizei>(what.size()),
                      glm::value_ptr(what.front()));
}

// Three vertices a facet with its normal, camera-relative ENU: the scene-frame hull vertices
// placed exactly (local -> ENU in double), then the camera subtracted, then narrowed to float;
// each with its body-frame position and its part's material.
void BoatPass::build_vertices(const glm::dvec3& camera_enu, double sun_elevation_deg) {
  vertices_.clear();
  for (std::size_t b = 0; b < fleet_->size(); ++b) {
    const std::vector<glm::dvec3> local = fleet_->hull_vertices(b);
    const vessel::HullMesh& hull = fleet_->vessel(b).config().hull;
    std::vector<glm::dvec3> enu;
    enu.reserve(local.size());
    for (const glm::dvec3& v : local) enu.push_back(frame_->local_to_enu({v.x, v.y, v.z}) - camera_enu);
    std::vector<Vertex> part_vertex;  // per part, its material (positions filled per corner)
    for (const int code : appearance_->boats[b].part_codes) {
      const lcc::MaterialProperties& m = *appearance_->materials.find(code);
      part_vertex.push_back({{}, {}, {}, glm::vec3(glm::dvec3(m.albedo[0], m.albedo[1], m.albedo[2])),
                             glm::vec4(static_cast<float>(code), static_cast<float>(m.temperature(sun_elevation_deg)),
                                       static_cast<float>(m.specular), static_cast<float>(m.shininess)),
                             static_cast<float>(b)});
    }
    for (std::size_t t = 0; t < hull.triangles.size(); ++t) {
      const auto& triangle = hull.triangles[t];
      const glm::dvec3 &a = enu[triangle[0]], &c1 = enu[triangle[1]], &c2 = enu[triangle[2]];
      const glm::dvec3 cross = glm::cross(c1 - a, c2 - a);
      const double area = glm::length(cross);
      if (!(area > 0.0)) continue;  // degenerate facets draw nothing
      Vertex vertex = part_vertex[hull.part_of(t)];
      vertex.normal = glm::vec3(cross / area);
      for (int k = 0; k < 3; ++k) {
        vertex.position_rel = glm::vec3(enu[triangle[static_cast<std::size_t>(k)]]);
        vertex.position_body = glm::vec3(hull.vertices[triangle[static_cast<std::size_t>(k)]]);
        vertices_.push_back(vertex);
      }
    }
  }
  triangles_ = vertices_.size() / 3;
}

void BoatPass::draw(const SensorView& view, const Lighting& lighting) {
  const double sun_elevation_deg =
      std::asin(std::clamp(lighting.sun_direction_enu.z, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  build_vertices(view.pose.position_enu, sun_elevation_deg);
  if (vertices_.empty()) return;
  buffer_.upload(vertex_array_.name(), sizeof(Vertex), vertices_.data(), vertices_.size() * sizeof(Vertex));
  const GLuint p = program_.name();
  use_view_program(p, view, lighting);
  glBindVertexArray(vertex_array_.name());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
}

}  // namespace littoral::render
