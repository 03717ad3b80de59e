#pragma once
// The plan: what a scene needs and why, decided once (docs/design.md, "The scene decides").
// Every part of a frame — the terrain and its renderer, the clipmap level set and its layers,
// land-cover splatting, the ocean, the boats, each sensor's passes and images, the ladar, the
// infrared bands, the outputs and their file names — is a typed entry here with the reason it
// is in or out. The world (src/world) and the frame renderer (src/render) are built from the
// plan and nothing else decides what runs; `littoral plan` prints it (or writes it as JSON).
//
// Built from the scene alone, plus the facts of its terrain package where that exists (its
// manifest and how much sea it holds): without them, the decisions that depend on the package
// (the level count, the class layer, the sea) say so and stay open.

#include "scene/scene.hpp"

#include "package/manifest.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace littoral {

// One decision: whether a part of the frame is built, and why (or why not).
struct Decision {
  bool in = false;
  std::string reason;
};

// What the plan needs to know about the terrain package; none before it is prepared.
struct PackageFacts {
  std::string location;
  package::PackageManifest manifest;
  std::uint64_t sea_cells = 0;  // clipmap::count_sea_cells: 0, no ocean can be drawn
};
// Opens the package at `location` (directory, URL or GDAL path) and counts its sea.
PackageFacts probe_package(const std::string& location);

struct PlannedData {
  std::string role;  // e.g. "elevation"
  std::string path;
};

struct TerrainPlan {
  TerrainRenderer renderer = TerrainRenderer::kClipmap;  // the land pass: clipmap or mesh
  std::optional<std::string> package;  // the package read: the scene's, or the prepared cache
  bool prepare_package = false;        // from the DEM into the cache before the first frame
  Decision geoid;                      // DEM heights above the EGM96 geoid
  Decision classes;                    // a land-cover class layer on the land
  std::vector<PlannedData> data;
};

// The clipmap levels of the frame (Losasso & Hoppe 2004): one layout, one viewer snap, one level
// decision a frame for land and sea. Level l has cells of s_0 2^(l - water_finer), s_0 the
// package's; the land's layers are on levels [water_finer, water_finer + land_levels), the
// water's on every level that holds sea.
struct LevelSetPlan {
  Decision decision;
  int n = 0;
  std::optional<int> land_levels;  // 0: the land is the reference mesh; none: not yet known
  int water_finer = 0;             // levels finer than the package's cells (the sea's alone)
  std::optional<int> levels;       // in all
  clipmap::LevelDrop drop = clipmap::LevelDrop::kPixel;
  bool centre_auto = true;  // render.clipmap_centre: on the footprint where it serves better
  double range_error_m = 0.0;  // render.range_error_m (0: the drop rule alone)
  Decision streaming;
  int upload_budget_kib = 0;
  int io_threads = 0;
};

struct OceanPlan {
  Decision decision;
  std::optional<std::uint64_t> sea_cells;  // none: the package is not prepared yet
  double reach_m = 0.0;  // the water levels reach this far: each sensor's horizon or range
  double finest_cell_m = 0.0;  // the finest water level's cell is at most this ([ocean])
};

struct PlannedBoat {
  std::string name;
  std::size_t hot_spots = 0;
};

struct BoatsPlan {
  Decision decision;
  std::vector<PlannedBoat> boats;
};

// The passes a sensor's frame draws into its targets, in this order (render/frame_renderer.hpp).
enum class PassKind { kSky, kLand, kWater, kBoats, kPuffs };
const char* to_string(PassKind pass);

struct SensorPlan {
  std::string name;
  int width_px = 0;
  int height_px = 0;
  std::vector<PassKind> passes;
  std::vector<ImageKind> images;  // what the frame holds (range, visual, mwir, lwir)
  bool ladar = false;             // a flash ladar: G-buffer and signal model
  int ladar_subsamples = 0;       // a second G-buffer draw at this many samples a side (> 1)
  bool gbuffer = false;           // the G-buffer's surface is read back (ladar, infrared)
  std::vector<std::string> file_suffixes;  // of the files written per frame (output/file_names.hpp)
  std::vector<std::string> files;          // written for frame 0, relative to the output directory
};

struct Plan {
  TerrainPlan terrain;
  LevelSetPlan levels;
  Decision splat;      // lcc.regions: the land cover's tileable regions
  Decision visual;     // the visual image (and with it the sky pass and visual attribute sets)
  Decision mwir, lwir;  // infrared bands, converted once (the "mode switch")
  Decision ladar;
  OceanPlan ocean;
  BoatsPlan boats;
  Decision wakes;    // wave particles behind the boats under way
  Decision puffs;    // billboard spray and plumes (the puffs pass)
  Decision exr, png, sidecar;
  Decision points;   // LAS / PLY point clouds of the ladars' frames
  Decision geotiff;  // each frame's range as a height raster
  std::vector<SensorPlan> sensors;

  // Every decision by name ("terrain.geoid", "pass.water" ...), in or out, for printing.
  struct Entry {
    std::string name;
    Decision decision;
  };
  std::vector<Entry> entries() const;
  bool has_subsystem(const std::string& name) const;  // an entry that is in
  // The reason given for an entry that is in; empty when there is none.
  std::string subsystem(const std::string& name) const;
  const SensorPlan& sensor(const std::string& name) const;
};

// Throws SceneError for what only the plan can check. `package`: the facts of the package the
// scene renders, where it exists (render always has them; `littoral plan` when it is prepared).
Plan make_plan(const Scene& scene, const std::optional<PackageFacts>& package = std::nullopt);

// The plan with the facts of the scene's package where one exists already (the scene's own, or
// the cache's prepared from its DEM), preparing none: what `littoral plan` shows.
Plan plan_of(const Scene& scene);

nlohmann::json plan_json(const Plan& plan);

}  // namespace littoral
