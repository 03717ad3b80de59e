#pragma once
// The ocean a scene's [ocean] table asks for (docs/scene-file.md, "Ocean"): the sea state and
// cascade configuration of ocean_surface.hpp, seeded from the scene's seed so that the waves are
// a pure function of the scene and the frame's time.

#include "scene/scene.hpp"
#include "ocean/ocean_surface.hpp"

#include <cstdint>

namespace littoral {

// `queried`: the physics query samples this sea (boats), so it has the orbital velocities and the
// depth bands' derivatives as well as what drawing needs.
ocean::OceanConfig ocean_config(const OceanSceneConfig& scene_ocean, std::uint64_t scene_seed,
                                bool queried);

}  // namespace littoral
