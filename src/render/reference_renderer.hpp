#pragma once
// The reference renderer on its own: the full-resolution mesh's land pass (reference_land_pass.hpp)
// and, for a visual image, the sky, in a frame of their own — the yardstick the clipmap's tests
// and `littoral bench clipmap` measure against (frame_renderer.hpp composes the same land pass
// with the sea and the boats). Needs a current OpenGL 4.5 context.

#include "output/frame_images.hpp"
#include "render/frame_targets.hpp"
#include "render/reference_land_pass.hpp"
#include "render/sky_pass.hpp"
#include "render/view.hpp"
#include "terrain/terrain_mesh.hpp"

#include <optional>

namespace littoral::render {

class ReferenceRenderer {
 public:
  // `mesh` must outlive the renderer.
  ReferenceRenderer(const terrain::TerrainMesh& mesh, bool with_visual);

  output::FrameImages render(const SensorView& view, const Lighting& lighting);

  std::size_t triangle_count() const { return land_.triangles(); }
  const FrameTimings& last_timings() const { return timings_; }

 private:
  bool with_visual_;
  FrameTargets targets_;
  std::optional<SkyPass> sky_;
  ReferenceLandPass land_;
  FrameTimings timings_;
};

}  // namespace littoral::render
