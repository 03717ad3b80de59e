#pragma once
// The terrain package prepared from a scene's DEM (and its land cover, bathymetry and water
// mask) into the cache (scene/terrain_cache.hpp), when the plan reads one: prepared now when it
// is missing or its inputs have changed since.

#include "scene/scene.hpp"

namespace littoral::app {

// Prepares prepared_package_dir(scene) from the scene's DEM unless its cache stamp matches.
void prepare_terrain_package(const Scene& scene, bool quiet);

}  // namespace littoral::app
