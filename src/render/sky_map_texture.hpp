#pragma once
// A sky map (radiometry/sky_map.hpp) as an OpenGL cubemap: the faces are already in GL's order
// and orientation with cube x, y, z = east, north, up, so shaders sample it with the ENU view
// direction. GL code only moves data.

#include "gl/objects.hpp"
#include "radiometry/sky_map.hpp"

namespace littoral::render {

// RGB32F for three channels, R32F for one; linear filtering within faces.
gl::Texture upload_sky_map(const radiometry::SkyMap& map);

}  // namespace littoral::render
