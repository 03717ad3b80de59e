#pragma once
// The world of a scene, without GL (docs/design.md, "The frame"): what the plan asks for of the
// terrain (the package, and the full-resolution mesh when the land is drawn by the reference
// renderer), the still water and its depth from the package, the FFT ocean — one copy, which the
// fleet samples at each physics step and the water pass draws at the frame's time — the fleet on
// its fixed physics step, each sensor's pose at a time (trajectories, boat mounts) and the ground
// truth a frame records. It steps deterministically from the scene's start time: any frame, in
// any order or shard, sees the same world. Render passes read it and hold no simulation state.

#include "geo/scene_frame.hpp"
#include "geo/sensor_pose.hpp"
#include "ocean/field_texels.hpp"
#include "ocean/ocean_surface.hpp"
#include "package/package_reader.hpp"
#include "points/ladar_points.hpp"
#include "scene/plan.hpp"
#include "scene/scene.hpp"
#include "terrain/dem_reader.hpp"
#include "terrain/terrain_mesh.hpp"
#include "vessel/appearance.hpp"
#include "vessel/fleet.hpp"
#include "vessel/fleet_puffs.hpp"
#include "world/ground_truth.hpp"
#include "world/still_water.hpp"

#include <future>
#include <memory>
#include <optional>

namespace littoral::world {

// The package's elevation layer as a DEM for the reference renderer: already on the scene frame's
// grid (read nearest, no resampling), heights above the datum the manifest records.
terrain::DemSource package_as_dem(const package::TerrainPackage& package);

class World {
 public:
  // Opens and builds what `plan` asks for (`scene` and `plan` must outlive the world). Throws
  // InputError or DataError for a package or DEM that cannot be read.
  World(const Scene& scene, const Plan& plan);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Scene& scene() const { return *scene_; }
  const Plan& plan() const { return *plan_; }
  const geo::SceneFrame& frame() const { return frame_; }

  // The terrain package; null when the plan reads none (a reference mesh of a DEM, no sea).
  const package::TerrainPackage* package() const { return package_ ? &*package_ : nullptr; }
  // The full-resolution mesh of the reference renderer's land; null for the clipmap's.
  const terrain::TerrainMesh* reference_mesh() const { return mesh_ ? &*mesh_ : nullptr; }
  const terrain::DemInfo* reference_dem() const { return mesh_ ? &dem_ : nullptr; }
  // The still water of the package; null without a package.
  const StillWater* still_water() const { return still_water_ ? &*still_water_ : nullptr; }
  // The sea level (above the ellipsoid) at a scene-frame point: the package's datum zero (0
  // without a package).
  double sea_level_m(double x_m, double y_m) const;

  // The drawn sea, evaluated at time_s() (all its bands) once advance_to() has run; null when
  // the plan has no ocean.
  const ocean::OceanSurface* ocean() const { return ocean_.get(); }
  // Foam coverage of deep-water cascade `index` at time_s(), N x N in [0, 1] (the ocean's foam
  // off: none).
  const std::vector<float>& foam(int index) const { return foam_.at(static_cast<std::size_t>(index)); }
  // The ocean's fields at its time as the water pass's textures hold them, with their mip chains
  // (ocean/field_texels.hpp): one per band and cascade, band-major, deep water's with its foam.
  // Built by the first call at each time on the caller's threads; once a caller has asked, the
  // evaluation ahead (below) builds them too, on its thread. Needs the ocean.
  const std::vector<ocean::FieldTexels>& field_texels();
  // Whether field_texels() holds the ocean's time already (built ahead, or asked for before).
  bool field_texels_current() const {
    return ocean_ && ocean_->complete() && texels_s_ == ocean_->time();
  }
  // The boats; null without [[boat]] tables.
  const vessel::Fleet* fleet() const { return fleet_.get(); }
  // The spray, plumes and emitters' puffs; null when the plan has no puffs pass.
  const emitters::ParticleCloud* puffs() const { return puffs_ ? &puffs_->cloud() : nullptr; }
  // Spray puffs boat i has launched since the start (0 without puffs).
  std::uint64_t spray_launched(std::size_t i) const { return puffs_ && fleet_ ? puffs_->spray_launched(i) : 0; }
  // The material table every sensor sees: the built-in classes and the boats' parts.
  const vessel::FleetAppearance& appearance() const { return appearance_; }
  // For each material code the index of the boat whose part it is (-1: none; each part has a
  // code of its own): the point clouds' boat labels.
  points::BoatOfMaterial boat_of_material() const;

  // Brings the world to scene time `t_s`: the fleet to its last physics step at or before it
  // (restarting from the start when t goes back), then the ocean's every band at t_s (or the
  // evaluation ahead at t_s swapped in, below).
  void advance_to(double t_s);
  // The time the next advance_to() will most likely ask for (a scenario's next frame): the
  // ocean's evaluation at t_s starts at once on a thread of its own, into a second OceanSurface
  // that advance_to(t_s) swaps in when done, so that the sea's update overlaps the current
  // frame's drawing instead of preceding the next frame's. The fields and the foam are a
  // function of time alone (ocean_surface.hpp, foam.hpp): the bytes are those of the update in
  // place. The fleet's steps between the frames go on evaluating the bands under the boats in
  // the first surface (the swap exchanges the surfaces' contents, not the fleet's pointer). An
  // advance_to() to another time waits for it and discards it; a second call while one runs
  // does nothing.
  void evaluate_ahead(double t_s);
  double time_s() const { return time_s_; }
  // What the last advance_to() cost: the fleet's physics steps and the ocean's evaluation
  // (fields and foam) on the caller's thread, including any wait for the evaluation ahead, ms.
  double last_fleet_ms() const { return fleet_ms_; }
  double last_ocean_ms() const { return ocean_ms_; }
  // The evaluation ahead that the last advance_to() swapped in: what it took on its own thread,
  // ms (0: none was swapped in).
  double last_ocean_ahead_ms() const { return ocean_ahead_ms_; }

  // `sensor` with its pose at time_s(): its trajectory's, or its boat mount's (a stabilised
  // mount at an offset in the boat's heading frame, turned with the boat's heading).
  SensorConfig posed(const SensorConfig& sensor) const;
  geo::SensorPose pose(const SensorConfig& sensor) const;

  GroundTruth ground_truth() const;

 private:
  void build_ocean();
  void build_fleet(bool wakes);
  void build_puffs();
  // The fleet (and the puffs, launched after each of its steps) to t_s.
  void advance_fleet(double t_s);
  glm::dvec3 wind_mps() const;

  const Scene* scene_;
  const Plan* plan_;
  geo::SceneFrame frame_;
  std::optional<package::TerrainPackage> package_;
  terrain::DemInfo dem_;
  std::optional<terrain::TerrainMesh> mesh_;
  std::optional<StillWater> still_water_;
  std::unique_ptr<ocean::OceanSurface> ocean_;
  std::unique_ptr<vessel::Fleet> fleet_;
  std::unique_ptr<vessel::FleetPuffs> puffs_;
  long long puff_steps_ = 0;
  bool told_puff_budget_ = false;
  vessel::FleetAppearance appearance_;
  double time_s_ = 0.0;
  bool told_wake_budget_ = false;
  bool told_foam_budget_ = false;
  std::vector<std::vector<float>> foam_;  // per deep cascade, at time_s_
  double fleet_ms_ = 0.0, ocean_ms_ = 0.0, ocean_ahead_ms_ = 0.0;
  // The ocean evaluated ahead (evaluate_ahead): its surface and foam, the time, and the
  // evaluation running on its own thread (its ms); declared last, so that it is waited for
  // before what it writes is destroyed.
  std::unique_ptr<ocean::OceanSurface> ocean_ahead_;
  std::vector<std::vector<float>> foam_ahead_;
  // field_texels(): those of the ocean's time (texels_s_), and whether the evaluation ahead
  // builds them (a caller has asked for them) into texels_ahead_.
  std::vector<ocean::FieldTexels> texels_, texels_ahead_;
  std::optional<double> texels_s_;
  bool texels_wanted_ = false, texels_ahead_built_ = false;
  double ahead_s_ = 0.0;
  std::future<double> ahead_;
};

}  // namespace littoral::world
