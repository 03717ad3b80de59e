#pragma once
// The uniforms every pass's shaders share, set from the view and the lighting (render/view.hpp).
// Needs a current OpenGL 4.5 context.

#include "render/view.hpp"

#include <epoxy/gl.h>

namespace littoral::render {

// Binds `program` and sets the view and lighting uniforms every pass's shaders share (those a
// shader lacks are ignored): view-projection, maximum range, sun, horizon and zenith, haze.
void use_view_program(GLuint program, const SensorView& view, const Lighting& lighting);
// The visual sky map (Lighting::sky_map) for a current `program` with a samplerCube sky_map at
// kSkyMapUnit and a bool use_sky_map (shaders/sky.frag, water.frag).
constexpr int kSkyMapUnit = 7;
void bind_sky_map(GLuint program, const Lighting& lighting);

}  // namespace littoral::render
