#pragma once
// The frame set-up both terrain renderers share: size, bind and clear the targets, draw the sky
// (visual image only), reversed-Z depth state, and the terrain program with the uniforms of
// shaders/reference_terrain.frag (view-projection, maximum range, sun, haze). The caller then
// sets its own uniforms and draws.

#include "render/frame_targets.hpp"
#include "render/view.hpp"
#include "render/view_uniforms.hpp"
#include "render/sky_pass.hpp"

#include <chrono>

namespace littoral::render {

void begin_terrain_pass(FrameTargets& targets, const SkyPass* sky, const gl::Program& program,
                        const SensorView& view, const Lighting& lighting);

// The end of both renderers' frames: waits for the draws (their time, from `draw_start`, goes
// into timings.draw_ms), reads the attachments back (timings.read_back_ms) and unbinds.
output::FrameImages end_terrain_pass(FrameTargets& targets, bool with_visual, bool with_surface,
                                     std::chrono::steady_clock::time_point draw_start,
                                     FrameTimings& timings);

}  // namespace littoral::render
