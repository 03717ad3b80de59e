#include "render/terrain_pass.hpp"

namespace littoral::render {

void begin_terrain_pass(FrameTargets& targets, const SkyPass* sky, const gl::Program& program,
                        const SensorView& view, const Lighting& lighting) {
  targets.ensure_size(view.intrinsics.width_px, view.intrinsics.height_px);
  targets.bind_and_clear();
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glDisable(GL_CULL_FACE);
  if (sky) sky->draw(targets.framebuffer(), view.intrinsics, view.pose, lighting);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);  // reversed Z: nearer is larger
  use_view_program(program.name(), view, lighting);
}

output::FrameImages end_terrain_pass(FrameTargets& targets, bool with_visual, bool with_surface,
                                     std::chrono::steady_clock::time_point draw_start,
                                     FrameTimings& timings) {
  glFinish();
  timings.draw_ms = milliseconds_since(draw_start);
  const auto start = std::chrono::steady_clock::now();
  output::FrameImages images = targets.read_back(with_visual, with_surface);
  timings.read_back_ms = milliseconds_since(start);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return images;
}

}  // namespace littoral::render
