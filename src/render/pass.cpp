#include "render/pass.hpp"

#include <algorithm>

namespace littoral::render {

output::FrameImages draw_frame(FrameTargets& targets, std::span<Pass* const> passes,
                               const SensorView& view, const Lighting& lighting, bool with_visual,
                               FrameTimings& timings) {
  const auto draw_start = std::chrono::steady_clock::now();
  targets.ensure_size(view.intrinsics.width_px, view.intrinsics.height_px);
  targets.bind_and_clear();
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glDisable(GL_CULL_FACE);
  for (Pass* pass : passes) {
    if (pass->uses_depth()) {
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_GREATER);  // reversed Z: nearer is larger
    } else {
      glDisable(GL_DEPTH_TEST);
    }
    pass->draw(view, lighting);
  }
  glFinish();
  timings.draw_ms = milliseconds_since(draw_start);
  const auto start = std::chrono::steady_clock::now();
  const bool veil = view.read_surface && std::any_of(passes.begin(), passes.end(), [](const Pass* pass) {
    return pass->kind() == PassKind::kPuffs;
  });
  output::FrameImages images = targets.read_back(with_visual, view.read_surface, veil);
  timings.read_back_ms = milliseconds_since(start);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return images;
}

}  // namespace littoral::render
