#include "scene/terrain_cache.hpp"

#include "scene/scene_reader.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace littoral {
namespace {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::string(value) : std::string();
}

}  // namespace

std::filesystem::path cache_root() {
  if (const std::string dir = environment("LITTORAL_CACHE_DIR"); !dir.empty()) return dir;
  if (const std::string dir = environment("XDG_CACHE_HOME"); !dir.empty()) {
    return std::filesystem::path(dir) / "littoral";
  }
  if (const std::string home = environment("HOME"); !home.empty()) {
    return std::filesystem::path(home) / ".cache" / "littoral";
  }
  return std::filesystem::temp_directory_path() / "littoral-cache";
}

std::string prepared_package_key(const Scene& scene) {
  const TerrainConfig& t = scene.terrain;
  char anchor[64];
  std::snprintf(anchor, sizeof anchor, "%.12f,%.12f", scene.anchor.lat_deg, scene.anchor.lon_deg);
  std::string text = "littoral-package-v1|dem=" + t.dem + "|srs=" + t.src_srs.value_or("") +
                     "|datum=" + to_string(t.vertical_datum) + "|resampling=" +
                     to_string(t.resampling) + "|anchor=" + anchor + "|lcc=" + t.lcc.value_or("") +
                     "|legend=" + t.legend.value_or("") + "|resolution=";
  if (t.resolution_m) {
    char resolution[32];
    std::snprintf(resolution, sizeof resolution, "%.9g", *t.resolution_m);
    text += resolution;
  }
  // Sea inputs enter the key only where a scene names them (older keys stay valid).
  if (t.bathymetry) text += "|bathymetry=" + *t.bathymetry;
  if (t.water_mask) text += "|water_mask=" + *t.water_mask;
  char key[17];
  std::snprintf(key, sizeof key, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  return key;
}

std::filesystem::path prepared_package_dir(const Scene& scene) {
  return cache_root() / "packages" / prepared_package_key(scene);
}

}  // namespace littoral
