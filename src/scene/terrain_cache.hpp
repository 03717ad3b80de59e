#pragma once
// Where the clipmap finds the terrain package of a scene that names a DEM: `littoral render`
// prepares it with `littoral prep` on first use into <cache>/packages/<key>, the key a hash of
// the DEM's path and every option prep takes from the scene (CRS, datum, resolution, resampling,
// anchor), and reuses it while the DEM file's size and modification time, and prep's revision
// (data-prep/prep.hpp), stay as recorded in the package's cache stamp. <cache> is $LITTORAL_CACHE_DIR, else $XDG_CACHE_HOME/littoral, else
// ~/.cache/littoral. Computing the place reads no file, so `littoral plan` can show it.

#include "scene/scene.hpp"

#include <filesystem>
#include <string>

namespace littoral {

std::filesystem::path cache_root();
// 16 hex digits (FNV-1a, 64 bits) over the scene's DEM path and prep options.
std::string prepared_package_key(const Scene& scene);
std::filesystem::path prepared_package_dir(const Scene& scene);

inline constexpr const char* kCacheStampFile = "littoral-cache.json";

}  // namespace littoral
