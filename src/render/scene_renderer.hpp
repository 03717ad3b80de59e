#pragma once
// The frame: what a scene needs, built in order. load_terrain() does the GL-free part: for the
// clipmap (the default) it opens the scene's terrain package and picks the level count; for the
// reference renderer it reads and warps the DEM (or the package's elevation layer) and builds
// the full-resolution mesh. SceneRenderer then draws every sensor of the scene with the passes
// the plan asks for (range always, visual when the scene wants it, the flash ladar for a sensor
// with a ladar table: the G-buffer, at the ladar's subsamples, through the same terrain pass,
// then the signal model of ladar/ladar_frame.hpp).

#include "core/scene.hpp"
#include "geo/scene_frame.hpp"
#include "geo/sensor_pose.hpp"
#include "ladar/ladar_record.hpp"
#include "ladar/signal_model.hpp"
#include "lcc/infrared.hpp"
#include "output/frame_images.hpp"
#include "output/sidecar.hpp"
#include "package/package_reader.hpp"
#include "render/clipmap_renderer.hpp"
#include "render/boat_pass.hpp"
#include "render/reference_renderer.hpp"
#include "terrain/dem_reader.hpp"
#include "terrain/terrain_mesh.hpp"

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace littoral::render {


struct TerrainScene {
  TerrainRenderer renderer = TerrainRenderer::kClipmap;
  // Reference renderer.
  terrain::DemInfo dem;
  terrain::TerrainMesh mesh;
  // Clipmap.
  std::optional<package::TerrainPackage> package;
  int clipmap_n = 0;
  int clipmap_levels = 0;
};

// The package's elevation layer as a DEM for the reference renderer: already on the scene
// frame's grid (read nearest, no resampling), heights above the datum the manifest records.
TerrainConfig package_as_dem(const package::TerrainPackage& package);

// Needs scene.terrain.package for the clipmap (the app prepares one from a DEM beforehand).
// Throws InputError when the package was prepared for another anchor.
TerrainScene load_terrain(const Scene& scene, const geo::SceneFrame& frame);

// Levels whose coarsest one reaches, from every sensor (every keyframe of a trajectory), the
// farthest corner of the package's extent (within the sensor's max range):
// 1 + ceil(log2(distance / level-0 half-width)).
int default_clipmap_levels(const Scene& scene, const geo::SceneFrame& frame,
                           const package::PackageManifest& manifest, int n);

struct SensorFrame {
  const SensorConfig* sensor = nullptr;
  geo::SensorPose pose;
  output::FrameImages images;
  output::RenderRecord record;
  FrameTimings timings;
  nlohmann::json ladar_record;  // null for a passive sensor: the ladar's parameters, statistics
  ladar::LadarTimings ladar_timings;
  ClipmapTimings clipmap;  // with the clipmap: uploads, culling, the finest level drawn
};

class SceneRenderer {
 public:
  // Needs a current OpenGL 4.5 context; `scene`, `frame` and `terrain` must outlive it.
  SceneRenderer(const Scene& scene, const geo::SceneFrame& frame, const TerrainScene& terrain);
  ~SceneRenderer();

  // Frame `frame_index` of the scenario, at its time (FramesConfig::time_of) unless `time_s`
  // says otherwise (the fly window's clock).
  SensorFrame render(const SensorConfig& sensor, int frame_index = 0,
                     std::optional<double> time_s = std::nullopt);
  // Switches the infrared images on or off in the running renderer (the terrain stays loaded):
  // each band newly switched to converts the class table to in-band radiance once. Returns the
  // time that took, ms. (The visual image is compiled into the terrain program: it stays as
  // the scene set it.)
  double set_infrared(bool mwir, bool lwir);
  // The sea drawn by the clipmap's water pass; null without one (no [ocean] table, the reference
  // renderer, or no sea in the package).
  const WaterPass* water() const;
  // The scene's boats (null without [[boat]] tables, or with the reference renderer).
  const vessel::Fleet* fleet() const { return fleet_.get(); }
  // The boats' parts' materials and hot spots; null without boats.
  const vessel::FleetAppearance* appearance() const { return fleet_ ? &appearance_ : nullptr; }
  // Keep the G-buffer's surface attachment (normal, class) in the frame's images (tests).
  void keep_surface(bool keep) { keep_surface_ = keep; }
  std::vector<SensorFrame> render_all(int frame_index = 0);

 private:
  output::FrameImages draw(const SensorView& view, SensorFrame& frame);
  void run_ladar(const SensorView& view, int frame_index, SensorFrame& frame);
  void run_infrared(const SensorView& view, SensorFrame& frame) const;
  const ladar::SignalModel& ladar_model(const SensorConfig& sensor);
  void build_ocean(const TerrainScene& terrain);
  void build_boats();
  nlohmann::json boats_record() const;
  SensorConfig on_boat(const SensorConfig& sensor) const;

  const Scene* scene_;
  const geo::SceneFrame* frame_;
  std::unique_ptr<ReferenceRenderer> reference_;
  std::unique_ptr<ClipmapRenderer> clipmap_;
  Lighting lighting_;
  gl::Texture sky_map_;  // the visual sky map, when the scene has one
  output::RenderRecord record_template_;
  std::map<std::string, ladar::SignalModel> ladars_;  // by sensor name
  // The infrared bands the scene asks for, converted once (the "mode switch").
  std::vector<std::pair<ImageKind, lcc::InfraredBand>> infrared_;
  std::map<ImageKind, lcc::InfraredConditions> ir_conditions_;  // read once (tables) per band
  bool keep_surface_ = false;
  std::optional<ocean::OceanConfig> ocean_;  // the drawn sea's configuration
  std::unique_ptr<vessel::Fleet> fleet_;
  // The material table every sensor uses: the built-in classes and the boats' parts.
  vessel::FleetAppearance appearance_{lcc::MaterialTable::builtin(), {}};
  std::unique_ptr<BoatPass> boat_pass_;
};

}  // namespace littoral::render
