#include "app/terrain_package.hpp"

#include "core/error.hpp"
#include "core/log.hpp"
#include "scene/scene_reader.hpp"
#include "scene/terrain_cache.hpp"
#include "data-prep/prep.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <system_error>

#include <unistd.h>

namespace littoral::app {
namespace {

// What the cache stamp records of an input: its path, size and modification time. A GDAL
// virtual path has no local file to stamp: it is prepared once and kept.
nlohmann::json file_stamp(const std::string& path) {
  nlohmann::json stamp = {{"path", path}};
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) return stamp;
  const auto time = std::filesystem::last_write_time(path, error);
  stamp["size"] = size;
  stamp["mtime_ns"] = error ? 0 : std::chrono::duration_cast<std::chrono::nanoseconds>(
                                      time.time_since_epoch()).count();
  return stamp;
}

// The DEM, and the land cover, legend, bathymetry, water mask and shelf where the scene names
// them; and prep's revision (a package from an older prep lacks what a newer one writes).
nlohmann::json inputs_stamp(const TerrainConfig& terrain) {
  nlohmann::json stamp = {{"dem", terrain.dem}, {"dem_file", file_stamp(terrain.dem)},
                          {"prep_revision", prep::kPrepRevision}};
  if (terrain.lcc) stamp["lcc_file"] = file_stamp(*terrain.lcc);
  if (terrain.legend) stamp["legend"] = file_stamp(*terrain.legend);
  if (terrain.bathymetry) stamp["bathymetry_file"] = file_stamp(*terrain.bathymetry);
  if (terrain.water_mask) stamp["water_mask_file"] = file_stamp(*terrain.water_mask);
  if (terrain.shelf_slope) stamp["shelf"] = {{"slope", *terrain.shelf_slope}, {"depth_m", terrain.shelf_depth_m}};
  return stamp;
}

bool stamp_matches(const std::filesystem::path& dir, const nlohmann::json& stamp) {
  std::ifstream file(dir / kCacheStampFile);
  if (!file || !std::filesystem::is_regular_file(dir / "manifest.json")) return false;
  const nlohmann::json recorded = nlohmann::json::parse(file, nullptr, false);
  return !recorded.is_discarded() && recorded == stamp;
}

prep::PrepOptions prep_options(const Scene& scene, const std::filesystem::path& out) {
  prep::PrepOptions options;
  options.dems = {scene.terrain.dem};
  options.lcc = scene.terrain.lcc;
  options.legend = scene.terrain.legend;
  options.bathymetry = scene.terrain.bathymetry;
  options.water_mask = scene.terrain.water_mask;
  options.shelf_slope = scene.terrain.shelf_slope;
  options.shelf_depth_m = scene.terrain.shelf_depth_m;
  options.src_srs = scene.terrain.src_srs;
  options.anchor = scene.anchor;
  options.resolution_m = scene.terrain.resolution_m;
  options.elevation_resampling = scene.terrain.resampling;
  options.vertical_datum = to_string(scene.terrain.vertical_datum);
  options.licence = "as the DEM's (prepared by littoral render for " +
                    scene.source_file.filename().string() + ")";
  options.out = out;
  return options;
}

}  // namespace

void prepare_terrain_package(const Scene& scene, bool quiet) {
  const std::filesystem::path dir = prepared_package_dir(scene);
  const nlohmann::json stamp = inputs_stamp(scene.terrain);
  if (!stamp_matches(dir, stamp)) {
    log::info("preparing the terrain package of {}{} into {}", scene.terrain.dem,
              scene.terrain.lcc ? " and " + *scene.terrain.lcc : std::string(), dir.string());
    std::error_code error;
    std::filesystem::remove_all(dir, error);
    std::filesystem::create_directories(dir.parent_path(), error);
    // Prepared under a name of its own, then moved into place: a render running beside this one
    // never sees half a package, and whichever finishes first wins.
    const std::filesystem::path mine = dir.string() + ".prep-" + std::to_string(getpid()) + "-" +
                                       std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
    prep::Progress progress(!quiet);
    prep::run_prep(prep_options(scene, mine), progress);
    std::ofstream(mine / kCacheStampFile) << stamp.dump(2) << '\n';
    std::filesystem::rename(mine, dir, error);
    if (error) {
      std::filesystem::remove_all(mine, error);
      if (!stamp_matches(dir, stamp)) {
        throw RuntimeFailure("cannot place the prepared terrain package at " + dir.string());
      }
    }
  }
}

}  // namespace littoral::app
