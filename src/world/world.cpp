#include "world/world.hpp"

#include "clipmap/level_store.hpp"
#include "core/check.hpp"
#include "core/log.hpp"
#include "core/parallel.hpp"
#include "scene/scene_ocean.hpp"
#include "scene/sensors.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace littoral::world {
namespace {

constexpr double kDegree = 180.0 / std::numbers::pi;

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The boat's yaw from east, counter-clockwise, radians.
double yaw_of(const vessel::VesselState& s) {
  const glm::dvec3 bow = s.orientation * glm::dvec3(1.0, 0.0, 0.0);
  return std::atan2(bow.y, bow.x);
}

// Every band's cascades' fields, deep water's with its foam, as the water pass uploads them.
void build_field_texels(const ocean::OceanSurface& ocean,
                        const std::vector<std::vector<float>>& foam,
                        std::vector<ocean::FieldTexels>& out) {
  const auto cascades = ocean.specs().size();
  out.resize(ocean.bands().size() * cascades);
  parallel_for(out.size(), [&](std::size_t layer) {
    const auto b = static_cast<int>(layer / cascades), c = static_cast<int>(layer % cascades);
    ocean::field_texels(ocean.cascade(b, c),
                        b == 0 ? foam.at(static_cast<std::size_t>(c)).data() : nullptr, out[layer]);
  });
}

}  // namespace

terrain::DemSource package_as_dem(const package::TerrainPackage& package) {
  terrain::DemSource dem;
  dem.dem = package.location() + "/" + package::layer_file(package::Layer::kElevation);
  dem.vertical_datum = package.manifest().vertical_datum == "egm96" ? terrain::VerticalDatum::kEgm96
                                                                    : terrain::VerticalDatum::kEllipsoid;
  dem.resolution_m = package.manifest().geotransform[1];
  dem.resampling = terrain::Resampling::kNearest;  // the grids coincide: no resampling at all
  return dem;
}

World::World(const Scene& scene, const Plan& plan)
    : scene_(&scene), plan_(&plan), frame_(scene.anchor), appearance_{lcc::MaterialTable::builtin(), {}},
      time_s_(scene.time_s) {
  if (plan.terrain.package) {
    package_ = package::TerrainPackage::open(*plan.terrain.package);
    const bool beyond = scene.ocean ? scene.ocean->sea_beyond_data : true;
    still_water_.emplace(*package_, frame_, beyond);
  }
  if (plan.terrain.renderer == TerrainRenderer::kReference) {
    // The package's elevation where there is a package (the scene's, or the one prepared from
    // its DEM for the sea: the land then lies on the sea's grid, datum and CRS), within the
    // scene's window and with its height offset; else the scene's DEM as it configures it.
    terrain::DemSource dem = package_ ? package_as_dem(*package_) : terrain::DemSource(scene.terrain);
    if (package_ && !scene.terrain.package) {
      dem.window = scene.terrain.window;
      dem.height_offset_m = scene.terrain.height_offset_m;
    }
    dem_ = terrain::probe_dem(dem, frame_);
    mesh_ = terrain::build_terrain_mesh(terrain::read_dem(dem, frame_), frame_);
    log::info("reference mesh: {} vertices, {} triangles", mesh_->vertex_count(), mesh_->triangle_count());
  }
  if (plan.ocean.decision.in) build_ocean();
  if (plan.boats.decision.in) build_fleet(plan.wakes.in);
  if (plan.puffs.in) build_puffs();
}

World::~World() = default;

double World::sea_level_m(double x_m, double y_m) const {
  return still_water_ ? still_water_->sea_level_m(x_m, y_m) : 0.0;
}

// One ocean for the whole world: the orbital velocities only when boats sample it.
void World::build_ocean() {
  LITTORAL_CHECK(package_.has_value(), "a package holding the sea");
  const OceanSceneConfig& config = *scene_->ocean;
  ocean_ = std::make_unique<ocean::OceanSurface>(
      ocean_config(config, scene_->seed, plan_->boats.decision.in));
  log::info("ocean: {} at {} m/s, Hs {:.2f} m, {} cascades of {}^2, {} depth bands",
            ocean::to_string(ocean_->config().sea.model), config.wind_speed_mps,
            ocean_->band_significant_height(0), ocean_->specs().size(), ocean_->config().n,
            ocean_->bands().size() - 1);
}

// The boats, on the world's sea (or calm water at the sea level), feeling the depth under them.
void World::build_fleet(bool wakes) {
  std::vector<vessel::BoatStart> starts;
  std::vector<vessel::HullMesh> hulls;
  for (const BoatConfig& boat : scene_->boats) {
    vessel::BoatStart start;
    start.config = boat;
    const LocalPosition at = std::holds_alternative<LocalPosition>(boat.position)
                                 ? std::get<LocalPosition>(boat.position)
                                 : frame_.to_local(std::get<GeodeticPosition>(boat.position));
    start.x_m = at.x_m;
    start.y_m = at.y_m;
    start.sea_level_m = sea_level_m(at.x_m, at.y_m);
    starts.push_back(std::move(start));
  }
  vessel::Fleet::DepthAt depth;
  if (ocean_) {
    const StillWater* water = &*still_water_;
    depth = [water](double x_m, double y_m) { return water->depth_m(x_m, y_m); };
  }
  fleet_ = std::make_unique<vessel::Fleet>(std::move(starts), ocean_.get(), scene_->time_s, frame_,
                                           std::move(depth));
  std::vector<const vessel::HullMesh*> meshes;
  for (std::size_t i = 0; i < fleet_->size(); ++i) meshes.push_back(&fleet_->vessel(i).config().hull);
  appearance_ = vessel::fleet_appearance(scene_->boats, meshes, lcc::MaterialTable::builtin(),
                                         scene_->source_file);
  if (wakes) fleet_->enable_wakes(scene_->wakes.particles, scene_->wakes.foam);
  log::info("boats: {} on {}{}", fleet_->size(), ocean_ ? "the FFT ocean" : "calm water",
            wakes ? ", with wakes" : "");
}

// The ocean's wind at 10 m, which the puffs drift in; still air without an ocean.
glm::dvec3 World::wind_mps() const {
  if (!ocean_) return glm::dvec3(0.0);
  const ocean::SeaState& sea = ocean_->config().sea;
  const ocean::WindDirection towards = ocean::wind_direction(sea);
  return {sea.wind_speed_mps * towards.x, sea.wind_speed_mps * towards.y, 0.0};
}

// Spray from the boats under way (when the plan has wakes), their plumes and the free emitters;
// the spray at the sea's temperature, plumes cooling to the air's.
void World::build_puffs() {
  std::vector<emitters::EmitterConfig> free;
  for (const FreeEmitterConfig& e : scene_->emitters) {
    emitters::EmitterConfig config = e.emitter;
    const LocalPosition at = std::holds_alternative<LocalPosition>(e.place)
                                 ? std::get<LocalPosition>(e.place)
                                 : frame_.to_local(std::get<GeodeticPosition>(e.place));
    config.position_m.x = at.x_m;
    config.position_m.y = at.y_m;
    free.push_back(std::move(config));
  }
  std::optional<vessel::SprayConfig> spray;
  if (plan_->wakes.in && scene_->wakes.spray.enabled) spray = scene_->wakes.spray;
  const lcc::MaterialProperties* sea = appearance_.materials.find(static_cast<int>(lcc::Material::kSeaWater));
  LITTORAL_CHECK(sea != nullptr, "the sea_water class");
  const double sun_elevation = scene_->sun.elevation_deg;
  puffs_ = std::make_unique<vessel::FleetPuffs>(
      fleet_.get(), std::move(free), spray, scene_->wakes.spray.max_particles, wind_mps(),
      scene_->infrared.air_temperature_k, sea->temperature(sun_elevation), scene_->time_s, scene_->seed,
      [this](double x_m, double y_m) { return sea_level_m(x_m, y_m); });
  log::info("puffs: {}", plan_->puffs.reason);
}

void World::advance_fleet(double t_s) {
  if (!puffs_) {
    if (fleet_) fleet_->advance_to(t_s);
    return;
  }
  const double start = scene_->time_s;
  const auto target = static_cast<long long>(std::floor((t_s - start) / vessel::kFleetStep_s + 1e-9));
  if (target < puff_steps_) {
    puffs_->reset();
    puff_steps_ = 0;
  }
  for (; puff_steps_ < target; ++puff_steps_) {
    const double t0 = start + static_cast<double>(puff_steps_) * vessel::kFleetStep_s;
    const double t1 = start + static_cast<double>(puff_steps_ + 1) * vessel::kFleetStep_s;
    if (fleet_) fleet_->advance_to(t1);
    puffs_->step(t0, t1);
  }
  if (fleet_) fleet_->advance_to(t_s);  // in step already, but for a time before the start
  if (puffs_->cloud().budget_bound() && !told_puff_budget_) {
    told_puff_budget_ = true;
    log::warn("puffs: the budget ([wakes] max_puffs = {}) binds at t = {:.2f} s: the oldest puffs are "
              "dropped (counted in the sidecar's puffs.dropped)",
              puffs_->cloud().max_particles(), t_s);
  }
}

void World::advance_to(double t_s) {
  auto start = std::chrono::steady_clock::now();
  fleet_ms_ = ocean_ms_ = ocean_ahead_ms_ = 0.0;
  advance_fleet(t_s);
  fleet_ms_ = milliseconds_since(start);
  if (fleet_ && fleet_->wakes() && fleet_->wakes()->budget_bound() && !told_wake_budget_) {
    told_wake_budget_ = true;
    log::warn("wakes: the particle budget ([wakes] max_particles = {}) binds at t = {:.2f} s: the "
              "weakest particles are dropped (counted in the sidecar's wakes.died_budget)",
              fleet_->wakes()->config().max_particles, t_s);
  }
  if (fleet_ && fleet_->foam() && fleet_->foam()->budget_bound() && !told_foam_budget_) {
    told_foam_budget_ = true;
    log::warn("wakes: the foam budget ([wakes] max_foam_patches = {}) binds at t = {:.2f} s: the "
              "faintest patches are dropped (counted in the sidecar's wakes.foam.died_budget)",
              fleet_->foam()->config().max_patches, t_s);
  }
  start = std::chrono::steady_clock::now();
  if (ocean_ && !(ocean_->complete() && ocean_->time() == t_s)) {
    if (ahead_.valid()) {
      const double ahead_ms = ahead_.get();  // rethrows what the evaluation ahead threw
      if (ahead_s_ == t_s) {
        std::swap(*ocean_, *ocean_ahead_);
        std::swap(foam_, foam_ahead_);
        if (texels_ahead_built_) std::swap(texels_, texels_ahead_);
        texels_s_ = texels_ahead_built_ ? std::optional<double>(t_s) : std::nullopt;
        ocean_ahead_ms_ = ahead_ms;
      }
    }
    if (!(ocean_->complete() && ocean_->time() == t_s)) {
      // Each deep cascade's foam beside the transforms, into the planes of the last frame.
      foam_.resize(ocean_->specs().size());
      ocean_->update(t_s, foam_);
      texels_s_.reset();
    }
    ocean_ms_ = milliseconds_since(start);
  }
  time_s_ = t_s;
}

void World::evaluate_ahead(double t_s) {
  if (!ocean_ || ahead_.valid() || (ocean_->complete() && ocean_->time() == t_s)) return;
  ahead_s_ = t_s;
  texels_ahead_built_ = texels_wanted_;
  ahead_ = std::async(std::launch::async, [this, t_s, config = ocean_->config()] {
    const auto start = std::chrono::steady_clock::now();
    // One thread: the frame it runs beside has the cores' other work (the rasteriser's threads).
    const SerialOnThisThread serial;
    if (!ocean_ahead_) ocean_ahead_ = std::make_unique<ocean::OceanSurface>(config);
    foam_ahead_.resize(ocean_ahead_->specs().size());
    ocean_ahead_->update(t_s, foam_ahead_);
    if (texels_ahead_built_) build_field_texels(*ocean_ahead_, foam_ahead_, texels_ahead_);
    return milliseconds_since(start);
  });
}

const std::vector<ocean::FieldTexels>& World::field_texels() {
  LITTORAL_CHECK(ocean_ != nullptr, "a world with an ocean");
  texels_wanted_ = true;
  if (!field_texels_current()) {
    build_field_texels(*ocean_, foam_, texels_);
    texels_s_ = ocean_->time();
  }
  return texels_;
}

SensorConfig World::posed(const SensorConfig& sensor) const {
  SensorConfig posed = sensor_at(frame_, sensor, time_s_);
  if (!sensor.follow || !fleet_) return posed;
  const double own_heading_deg = posed.attitude.heading_deg;
  for (std::size_t i = 0; i < fleet_->size(); ++i) {
    if (fleet_->config(i).name != sensor.follow->boat) continue;
    const vessel::VesselState& s = fleet_->vessel(i).state();
    const double yaw = yaw_of(s);
    const double c = std::cos(yaw), sn = std::sin(yaw);
    const SensorFollow& f = *sensor.follow;
    const double level = s.position.z;  // the boat's waterline
    posed.position = LocalPosition{s.position.x + c * f.x_m - sn * f.y_m,
                                   s.position.y + sn * f.x_m + c * f.y_m, level + f.z_m};
    posed.attitude.heading_deg =
        std::fmod(own_heading_deg + 90.0 - yaw * kDegree + 720.0, 360.0);
  }
  return posed;
}

geo::SensorPose World::pose(const SensorConfig& sensor) const {
  return geo::make_sensor_pose(frame_, posed(sensor));
}

GroundTruth World::ground_truth() const {
  GroundTruth truth;
  truth.time_s = time_s_;
  if (puffs_) {
    const emitters::ParticleCloud& cloud = puffs_->cloud();
    truth.puffs = PuffTruth{cloud.puffs(time_s_).size(), cloud.count(-1, emitters::PuffKind::kPlume),
                            cloud.dropped()};
  }
  if (!fleet_) return truth;
  if (const wake::WaveParticles* wakes = fleet_->wakes()) {
    const wake::WakeCounters& c = wakes->counters();
    truth.wakes = WakeTruth{wakes->particles().size(), wakes->volume_m3(), c.launched_abs_m3,
                            c.unlaunched_m3, c.broken_m3, c.split, c.died_shore, c.died_faded,
                            c.died_age, c.died_budget, {}};
    if (const wake::FoamPatches* foam = fleet_->foam()) {
      const wake::FoamCounters& f = foam->counters();
      truth.wakes->foam = WakeTruth::Foam{foam->patches().size(), f.laid_breaking, f.laid_trail,
                                          f.died_faded, f.died_budget};
    }
  }
  for (std::size_t i = 0; i < fleet_->size(); ++i) {
    const vessel::VesselState& s = fleet_->vessel(i).state();
    const glm::dvec3 bow = s.orientation * glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 port = s.orientation * glm::dvec3(0.0, 1.0, 0.0);
    BoatTruth boat;
    boat.name = fleet_->config(i).name;
    boat.local_m = s.position;
    boat.geodetic = frame_.to_geodetic({s.position.x, s.position.y, s.position.z});
    boat.heading_deg = std::fmod(90.0 - std::atan2(bow.y, bow.x) * kDegree + 360.0, 360.0);
    boat.pitch_deg = std::asin(std::clamp(bow.z, -1.0, 1.0)) * kDegree;
    boat.roll_deg = std::asin(std::clamp(port.z, -1.0, 1.0)) * kDegree;
    boat.velocity_mps = s.velocity;
    if (const wake::WaveParticles* wakes = fleet_->wakes()) {
      boat.wake_particles = wakes->count(static_cast<int>(i));
      boat.swept_volume_m3 = fleet_->swept_abs_volume_m3(i);
    }
    if (const wake::FoamPatches* foam = fleet_->foam()) {
      boat.foam_area_m2 = foam->area_m2(static_cast<int>(i));
      boat.foam_patches = foam->count(static_cast<int>(i));
    }
    if (puffs_) {
      const emitters::ParticleCloud& cloud = puffs_->cloud();
      boat.spray_puffs = cloud.count(static_cast<int>(i), emitters::PuffKind::kSpray);
      boat.spray_launched = puffs_->spray_launched(i);
      boat.plume_puffs = cloud.count(static_cast<int>(i), emitters::PuffKind::kPlume);
    }
    const double depth = fleet_->water_depth_m(i);
    if (std::isfinite(depth) && depth < clipmap::kDeepWater_m) boat.water_depth_m = depth;
    const vessel::HullMesh& hull = fleet_->vessel(i).config().hull;
    for (std::size_t p = 0; p < hull.parts.size(); ++p) {
      boat.part_material_codes[hull.parts[p].name] = appearance_.boats.at(i).part_codes.at(p);
    }
    truth.boats.push_back(std::move(boat));
  }
  return truth;
}

points::BoatOfMaterial World::boat_of_material() const {
  points::BoatOfMaterial boats(256, -1);
  for (std::size_t boat = 0; boat < appearance_.boats.size(); ++boat) {
    for (const int code : appearance_.boats[boat].part_codes) {
      if (code >= 0 && code < 256) boats[static_cast<std::size_t>(code)] = static_cast<std::int16_t>(boat);
    }
  }
  return boats;
}

}  // namespace littoral::world
