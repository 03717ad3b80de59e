#pragma once
// The terrain package a clipmap render streams: the scene's own (terrain.package), or the one
// prepared from its DEM into the cache (core/terrain_cache.hpp), prepared now when it is
// missing or its DEM has changed since.

#include "core/scene.hpp"

namespace littoral::app {

// The scene with terrain.package set when it renders through the clipmap; unchanged otherwise.
Scene with_terrain_package(Scene scene, bool quiet);

}  // namespace littoral::app
