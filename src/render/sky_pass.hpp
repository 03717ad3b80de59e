#pragma once
// The sky behind the terrain in the visual image: one full-screen triangle shaded from the
// horizon to the zenith colour by view direction (or looked up in the scene's visual sky map),
// drawn first, without depth, into the visual attachment only. Needs a current OpenGL 4.5 context.

#include "gl/objects.hpp"
#include "render/frame_targets.hpp"
#include "render/pass.hpp"

namespace littoral::render {

class SkyPass final : public Pass {
 public:
  // Draws into `targets` (which must outlive the pass).
  explicit SkyPass(const FrameTargets& targets);
  PassKind kind() const override { return PassKind::kSky; }
  bool uses_depth() const override { return false; }
  // Restores every draw buffer of the targets after drawing.
  void draw(const SensorView& view, const Lighting& lighting) override;

 private:
  const FrameTargets* targets_;
  gl::Program program_;
  gl::VertexArray empty_vertex_array_;
};

}  // namespace littoral::render
