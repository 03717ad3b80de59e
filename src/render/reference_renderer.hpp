#pragma once
// The reference renderer: draws the full-resolution TerrainMesh from a pinhole sensor into an
// ideal range image and (optionally) a sun-lit visual image. Vertices are made camera-relative
// in double precision on the CPU for every pose, so a 20 km range keeps millimetre precision;
// depth is reversed-Z float32. It is brute force on purpose and stays the exact reference the
// clipmap renderer is measured against. Needs a current OpenGL 4.5 context.

#include "render/view.hpp"
#include "gl/objects.hpp"
#include "output/frame_images.hpp"
#include "render/frame_targets.hpp"
#include "render/sky_pass.hpp"
#include "terrain/terrain_mesh.hpp"

#include <memory>
#include <vector>

namespace littoral::render {

class ReferenceRenderer {
 public:
  ReferenceRenderer(const terrain::TerrainMesh& mesh, bool with_visual);

  output::FrameImages render(const SensorView& view, const Lighting& lighting);

  std::size_t triangle_count() const { return index_count_ / 3; }
  const FrameTimings& last_timings() const { return timings_; }

 private:
  void upload_relative_vertices(const glm::dvec3& camera_enu);

  const terrain::TerrainMesh* mesh_;
  bool with_visual_;
  std::size_t index_count_ = 0;
  std::vector<glm::vec3> relative_positions_;
  gl::Buffer positions_;   // camera-relative, rewritten per pose
  gl::Buffer attributes_;  // normal, height, slope; static
  gl::Buffer indices_;
  gl::VertexArray vertex_array_;
  gl::Program terrain_program_;
  std::unique_ptr<SkyPass> sky_;  // with the visual image only
  FrameTargets targets_;
  FrameTimings timings_;
};

}  // namespace littoral::render
