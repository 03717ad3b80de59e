#pragma once
// The ocean a scene's [ocean] table asks for (docs/scene-file.md, "Ocean"): the sea state and
// cascade configuration of ocean_surface.hpp, seeded from the scene's seed so that the waves are
// a pure function of the scene and the frame's time. Plain C++.

#include "core/scene.hpp"
#include "ocean/ocean_surface.hpp"

#include <cstdint>

namespace littoral::ocean {

// `velocities`: also the orbital velocity fields (the physics query needs them; drawing does not).
OceanConfig ocean_config(const OceanSceneConfig& scene_ocean, std::uint64_t scene_seed,
                         bool velocities);

// Mean square slope of the waves the cascades resolve: the sum of k^2 times each mode's height
// variance over the deep-water cascades (the rest of the sea's slope variance is left to a
// sub-grid glint model).
double resolved_slope_variance(const OceanSurface& ocean);

// Cox & Munk (1954) mean square slope of a clean sea surface at wind speed U (m/s, 12.5 m):
// 0.003 + 5.12e-3 U.
double cox_munk_slope_variance(double wind_speed_mps);

}  // namespace littoral::ocean
