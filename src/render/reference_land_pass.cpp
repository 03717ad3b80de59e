#include "render/reference_land_pass.hpp"

#include "core/check.hpp"
#include "core/parallel.hpp"
#include "gl/shader_program.hpp"
#include "render/view_uniforms.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace littoral::render {
namespace {

struct StaticAttributes {
  glm::vec3 normal_enu;
  float height_m;
  float slope_deg;
};

}  // namespace

ReferenceLandPass::ReferenceLandPass(const terrain::TerrainMesh& mesh, bool with_visual)
    : mesh_(&mesh), index_count_(mesh.indices.size()) {
  LITTORAL_CHECK(mesh.vertex_count() > 0, "empty terrain mesh");
  const std::vector<std::string> defines =
      with_visual ? std::vector<std::string>{"WITH_VISUAL 1"} : std::vector<std::string>{};
  const std::array<gl::ShaderStage, 2> terrain_stages{
      gl::ShaderStage{GL_VERTEX_SHADER, "reference_terrain.vert"},
      gl::ShaderStage{GL_FRAGMENT_SHADER, "reference_terrain.frag"}};
  program_ = gl::build_program(terrain_stages, defines);

  std::vector<StaticAttributes> attributes(mesh.vertex_count());
  for (std::size_t i = 0; i < attributes.size(); ++i) {
    attributes[i] = {mesh.normals_enu[i], mesh.heights_m[i], mesh.slopes_deg[i]};
  }
  const auto bytes = [](const auto& vector) {
    return static_cast<GLsizeiptr>(vector.size() * sizeof(vector[0]));
  };
  attributes_ = gl::Buffer::create();
  glNamedBufferStorage(attributes_.name(), bytes(attributes), attributes.data(), 0);
  indices_ = gl::Buffer::create();
  glNamedBufferStorage(indices_.name(), bytes(mesh.indices), mesh.indices.data(), 0);
  positions_ = gl::Buffer::create();
  glNamedBufferStorage(positions_.name(),
                       static_cast<GLsizeiptr>(mesh.vertex_count() * sizeof(glm::vec3)), nullptr,
                       GL_DYNAMIC_STORAGE_BIT);
  relative_positions_.resize(mesh.vertex_count());

  vertex_array_ = gl::VertexArray::create();
  const GLuint vao = vertex_array_.name();
  glVertexArrayVertexBuffer(vao, 0, positions_.name(), 0, sizeof(glm::vec3));
  glVertexArrayVertexBuffer(vao, 1, attributes_.name(), 0, sizeof(StaticAttributes));
  glVertexArrayElementBuffer(vao, indices_.name());
  const std::array<std::array<GLuint, 4>, 4> layout{{
      // attribute, binding, components, offset
      {0, 0, 3, 0},
      {1, 1, 3, offsetof(StaticAttributes, normal_enu)},
      {2, 1, 1, offsetof(StaticAttributes, height_m)},
      {3, 1, 1, offsetof(StaticAttributes, slope_deg)},
  }};
  for (const auto& [attribute, binding, components, offset] : layout) {
    glEnableVertexArrayAttrib(vao, attribute);
    glVertexArrayAttribFormat(vao, attribute, static_cast<GLint>(components), GL_FLOAT, GL_FALSE,
                              offset);
    glVertexArrayAttribBinding(vao, attribute, binding);
  }
}

void ReferenceLandPass::prepare(const SensorView& view) {
  const glm::dvec3& camera_enu = view.pose.position_enu;
  const std::vector<glm::dvec3>& positions = mesh_->positions_enu;
  constexpr std::size_t kChunk = 16384;
  parallel_for((positions.size() + kChunk - 1) / kChunk, [&](std::size_t chunk) {
    const std::size_t end = std::min(positions.size(), (chunk + 1) * kChunk);
    for (std::size_t i = chunk * kChunk; i < end; ++i) {
      const glm::dvec3 relative = positions[i] - camera_enu;
      // Nodes without data are never indexed; keep their slot finite.
      relative_positions_[i] = std::isnan(relative.x) ? glm::vec3(0.0f) : glm::vec3(relative);
    }
  });
  glNamedBufferSubData(positions_.name(), 0,
                       static_cast<GLsizeiptr>(relative_positions_.size() * sizeof(glm::vec3)),
                       relative_positions_.data());
}

std::size_t ReferenceLandPass::gpu_bytes() const {
  return mesh_->vertex_count() * (sizeof(glm::vec3) + sizeof(StaticAttributes)) +
         index_count_ * sizeof(std::uint32_t);
}

void ReferenceLandPass::draw(const SensorView& view, const Lighting& lighting) {
  use_view_program(program_.name(), view, lighting);
  glBindVertexArray(vertex_array_.name());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
}

}  // namespace littoral::render
