#pragma once
// The frame set-up both terrain renderers share: size, bind and clear the targets, draw the sky
// (visual image only), reversed-Z depth state, and the terrain program with the uniforms of
// shaders/reference_terrain.frag (view-projection, maximum range, sun, haze). The caller then
// sets its own uniforms and draws.

#include "render/frame_targets.hpp"
#include "render/reference_renderer.hpp"
#include "render/sky_pass.hpp"

namespace littoral::render {

void begin_terrain_pass(FrameTargets& targets, const SkyPass* sky, const gl::Program& program,
                        const SensorView& view, const Lighting& lighting);

}  // namespace littoral::render
