#pragma once
// The land as the reference renderer draws it: the full-resolution TerrainMesh, its vertices
// made camera-relative in double precision on the CPU for every pose (prepare()), so a 20 km
// range keeps millimetre precision, drawn with reversed-Z float32 depth. Brute force on purpose:
// it stays the exact yardstick the clipmap is measured against, and draws into the same targets
// as the clipmap's land pass, so that the water and boat passes draw over either. Needs a
// current OpenGL 4.5 context.

#include "gl/objects.hpp"
#include "render/pass.hpp"
#include "terrain/terrain_mesh.hpp"

#include <glm/vec3.hpp>

#include <vector>

namespace littoral::render {

class ReferenceLandPass final : public Pass {
 public:
  // `mesh` must outlive the pass.
  ReferenceLandPass(const terrain::TerrainMesh& mesh, bool with_visual);

  PassKind kind() const override { return PassKind::kLand; }
  void prepare(const SensorView& view) override;
  void draw(const SensorView& view, const Lighting& lighting) override;
  std::size_t triangles() const override { return index_count_ / 3; }
  std::size_t gpu_bytes() const override;

 private:
  const terrain::TerrainMesh* mesh_;
  std::size_t index_count_ = 0;
  std::vector<glm::vec3> relative_positions_;
  gl::Buffer positions_;   // camera-relative, rewritten per pose
  gl::Buffer attributes_;  // normal, height, slope; static
  gl::Buffer indices_;
  gl::VertexArray vertex_array_;
  gl::Program program_;
};

}  // namespace littoral::render
