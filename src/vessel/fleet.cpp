#include "vessel/fleet.hpp"

#include "core/check.hpp"

#include "vessel/gridded_water.hpp"
#include "vessel/obj_hull.hpp"
#include "vessel/water_surface.hpp"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace littoral::vessel {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// The displacement at the design draft, rho V (box: L B T; Wigley: 4/9 L B T; a planing hull:
// its volume below the waterline, from the hydrostatics of the mesh in calm water).
double design_mass(const BoatConfig& boat, const HullMesh& hull, const WaterProperties& water) {
  if (boat.hull == HullShape::kPlaning) {
    const HullForces f = hull_forces(hull, HullPose{}, CalmWater(0.0), water, DragCoefficients{}, false);
    return water.density_kg_m3 * f.displaced_volume_m3;
  }
  const double block = boat.hull == HullShape::kBox ? 1.0 : 4.0 / 9.0;
  return water.density_kg_m3 * block * boat.length_m * boat.beam_m * boat.draft_m;
}

// The centre of gravity over the centre of buoyancy at the design waterline (a hull floats level
// there): x_B = -M_y / F_z of the calm-water hydrostatics about the body origin. The box and the
// Wigley hull are symmetric fore and aft (x_B = 0); the planing hull's buoyancy lies aft.
glm::dvec3 level_cog(const HullMesh& hull, const WaterProperties& water) {
  HullPose pose;  // cog at the body origin, so the torque is about it
  const HullForces f = hull_forces(hull, pose, CalmWater(0.0), water, DragCoefficients{}, false);
  if (!(f.hydrostatic.force.z > 0.0)) return glm::dvec3(0.0);
  return {-f.hydrostatic.torque.y / f.hydrostatic.force.z, 0.0, 0.0};
}

// The surface a boat feels: the ocean at the depth the boat felt (one depth for the whole hull;
// as OceanWater) or calm water at its still-water level, plus, with wakes, the wave particles at
// the undisplaced lattice point of the waves (the grid point the query inverts to, where the
// water pass adds the wake to the drawn vertex; calm water: the point itself), the boat's own
// young particles left out.
class FleetWater final : public WaterSurface {
 public:
  FleetWater(const ocean::OceanSurface* ocean, double level_m, double depth_m,
             const wake::WaveParticles* wakes = nullptr, int owner = -1, double own_age_s = 0.0)
      : ocean_(ocean), level_m_(level_m), depth_m_(depth_m), wakes_(wakes), owner_(owner),
        own_age_s_(own_age_s) {}
  WaterState at(double x_m, double y_m) const override {
    WaterState s{level_m_, glm::dvec3(0.0)};
    double px = x_m, py = y_m;
    if (ocean_) {
      const ocean::SurfaceSample sea = ocean_->sample(ocean::WaterPoint{x_m, y_m, depth_m_});
      s.height_m = level_m_ + sea.height_m;
      s.velocity = glm::dvec3(sea.velocity_mps[0], sea.velocity_mps[1], sea.velocity_mps[2]);
      px = sea.undisplaced[0];
      py = sea.undisplaced[1];
    }
    if (!wakes_) return s;
    const wake::WakeSample w = wakes_->at(px, py, owner_, own_age_s_);
    s.height_m += w.height_m;
    s.velocity += glm::dvec3(w.vx, w.vy, w.vz);
    return s;
  }

 private:
  const ocean::OceanSurface* ocean_;
  double level_m_, depth_m_;
  const wake::WaveParticles* wakes_;
  int owner_;
  double own_age_s_;
};

}  // namespace

HullMesh boat_hull(const BoatConfig& boat) {
  switch (boat.hull) {
    case HullShape::kBox: {
      HullMesh box = box_hull(boat.length_m, boat.beam_m, boat.draft_m + boat.freeboard_m);
      for (glm::dvec3& v : box.vertices) v.z -= boat.draft_m;  // z = 0 at the design waterline
      return box;
    }
    case HullShape::kObj: return read_obj_hull(boat.obj);
    case HullShape::kPlaning:
      return planing_hull(boat.length_m, boat.beam_m, boat.draft_m, boat.freeboard_m, boat.deadrise_deg);
    case HullShape::kWigley: break;
  }
  return wigley_hull(boat.length_m, boat.beam_m, boat.draft_m, boat.freeboard_m, 40, 12);
}

VesselConfig vessel_config(const BoatConfig& boat) {
  VesselConfig c;
  c.hull = boat_hull(boat);
  c.mass_kg = boat.mass_kg.value_or(design_mass(boat, c.hull, c.water));
  c.cog_body = boat.hull == HullShape::kPlaning ? level_cog(c.hull, c.water) : glm::dvec3(0.0);
  c.inertia_body = gyration_inertia(c.mass_kg, {0.35 * boat.beam_m, 0.25 * boat.length_m,
                                                0.25 * boat.length_m});
  c.added_mass_kg = {0.05 * c.mass_kg, 0.5 * c.mass_kg, 0.5 * c.mass_kg};
  c.thruster = {{-0.5 * boat.length_m, 0.0, -0.4 * boat.draft_m}, boat.max_thrust_n, boat.throttle,
                boat.rudder_deg * kDegree, 0.0};
  double x_lo = 0.0, x_hi = 0.0;
  for (const glm::dvec3& v : c.hull.vertices) x_lo = std::min(x_lo, v.x), x_hi = std::max(x_hi, v.x);
  c.water_grid_m = boat.water_grid_m.value_or((x_hi - x_lo) / 20.0);
  return c;
}

Fleet::Fleet(std::vector<BoatStart> boats, const std::optional<ocean::OceanConfig>& ocean,
             double start_time_s, const geo::SceneFrame& frame, DepthAt depth)
    : starts_(std::move(boats)), frame_(&frame), depth_(std::move(depth)), start_s_(start_time_s) {
  if (ocean) {
    ocean::OceanConfig config = *ocean;
    config.velocities = true;  // the drag uses the water's orbital velocity
    config.band_derivatives = true;  // and the query over shallow water the bands' derivatives
    config.foam = false;
    // The same cascades (seed, spectra, depth bands) as the drawn sea; without depths, deep
    // water alone.
    if (!depth_) config.depth_bands_m.clear();
    own_ocean_ = std::make_unique<ocean::OceanSurface>(config);
    ocean_ = own_ocean_.get();
  }
  reset();
}

Fleet::Fleet(std::vector<BoatStart> boats, ocean::OceanSurface* ocean, double start_time_s,
             const geo::SceneFrame& frame, DepthAt depth)
    : starts_(std::move(boats)), frame_(&frame), ocean_(ocean), depth_(std::move(depth)),
      start_s_(start_time_s) {
  LITTORAL_CHECK(!ocean || ocean->config().velocities, "a shared ocean with orbital velocities");
  LITTORAL_CHECK(!ocean || ocean->config().band_derivatives,
                 "a shared ocean with its depth bands' derivatives");
  reset();
}

void Fleet::reset() {
  vessels_.clear();
  autopilots_.clear();
  for (const BoatStart& start : starts_) {
    VesselState state;
    state.position = {start.x_m, start.y_m, start.sea_level_m};
    // Heading clockwise from north; the body's x axis (the bow) turned from east to it.
    const double yaw = (90.0 - start.config.heading_deg) * kDegree;
    state.orientation = glm::angleAxis(yaw, glm::dvec3(0.0, 0.0, 1.0));
    state.velocity = state.orientation * glm::dvec3(start.config.speed_mps, 0.0, 0.0);
    vessels_.emplace_back(vessel_config(start.config), state);
    std::optional<Autopilot> pilot;
    if (!start.config.waypoints.empty()) {
      AutopilotConfig config;
      for (const auto& waypoint : start.config.waypoints) {
        config.waypoints.push_back(std::holds_alternative<GeodeticPosition>(waypoint)
                                       ? std::get<GeodeticPosition>(waypoint)
                                       : frame_->to_geodetic(std::get<LocalPosition>(waypoint)));
      }
      config.cruise_speed_mps = start.config.cruise_speed_mps;
      config.arrival_radius_m = start.config.arrival_radius_m;
      pilot.emplace(std::move(config), *frame_);
    }
    autopilots_.push_back(std::move(pilot));
  }
  depths_.clear();
  lengths_.clear();
  beams_.clear();
  sterns_.clear();
  for (std::size_t i = 0; i < starts_.size(); ++i) {
    const BoatStart& start = starts_[i];
    depths_.push_back(depth_ ? depth_(start.x_m, start.y_m) : ocean::kDeep);
    double x_lo = 0.0, x_hi = 0.0, y_lo = 0.0, y_hi = 0.0;
    for (const glm::dvec3& v : vessels_[i].config().hull.vertices) {
      x_lo = std::min(x_lo, v.x), x_hi = std::max(x_hi, v.x);
      y_lo = std::min(y_lo, v.y), y_hi = std::max(y_hi, v.y);
    }
    lengths_.push_back(x_hi - x_lo);
    beams_.push_back(y_hi - y_lo);
    sterns_.push_back(x_lo);
  }
  wakes_.reset();
  accumulators_.clear();
  if (wake_config_) {
    wakes_.emplace(*wake_config_, depth_ ? wake::WaveParticles::DepthAt(depth_) : wake::WaveParticles::DepthAt{});
    accumulators_.resize(vessels_.size());
  }
  foam_.reset();
  if (wake_config_ && foam_config_ && foam_config_->enabled) {
    const glm::dvec2 wind = wind_mps();
    foam_.emplace(*foam_config_, wind.x, wind.y);
  }
  last_sterns_.assign(vessels_.size(), std::nullopt);
  steps_ = 0;
}

void Fleet::enable_wakes(const wake::WakeConfig& config, const wake::FoamConfig& foam) {
  wake_config_ = config;
  foam_config_ = foam;
  reset();
}

double Fleet::own_wake_delay_s(std::size_t i) const {
  const glm::dvec3& v = vessels_[i].state().velocity;
  return std::clamp(2.0 * lengths_[i] / std::max(std::hypot(v.x, v.y), 1.0), 1.0, 30.0);
}

glm::dvec2 Fleet::wind_mps() const {
  if (!ocean_) return glm::dvec2(0.0);
  const ocean::SeaState& sea = ocean_->config().sea;
  const ocean::WindDirection towards = ocean::wind_direction(sea);
  return {sea.wind_speed_mps * towards.x, sea.wind_speed_mps * towards.y};
}

WaterState Fleet::water_at(std::size_t i, double x_m, double y_m) const {
  const wake::WaveParticles* wakes = wakes_ ? &*wakes_ : nullptr;
  return FleetWater(ocean_, starts_.at(i).sea_level_m, depths_.at(i), wakes, static_cast<int>(i),
                    wakes ? own_wake_delay_s(i) : 0.0)
      .at(x_m, y_m);
}

void Fleet::advance_to(double t_s) {
  const auto target = static_cast<long long>(std::floor((t_s - start_s_) / kFleetStep_s + 1e-9));
  if (target < steps_) reset();
  for (; steps_ < target; ++steps_) {
    const double t = start_s_ + static_cast<double>(steps_) * kFleetStep_s;
    if (ocean_) update_ocean(t);
    for (std::size_t i = 0; i < vessels_.size(); ++i) step_boat(i);
    if (wakes_) step_wakes();
  }
}

// One physics step of boat i on the sea at its depth, plus the wakes when they are on (whose
// particles hold still while every boat steps, so the order of the boats does not matter).
void Fleet::step_boat(std::size_t i) {
  if (autopilots_[i]) autopilots_[i]->steer(vessels_[i], kFleetStep_s);
  if (!wakes_) {
    vessels_[i].step(kFleetStep_s, FleetWater(ocean_, starts_[i].sea_level_m, depths_[i]));
    return;
  }
  const FleetWater water(ocean_, starts_[i].sea_level_m, depths_[i], &*wakes_, static_cast<int>(i),
                         own_wake_delay_s(i));
  vessels_[i].step(kFleetStep_s, water);
  // The swept volume on the same surface, sampled on the boat's water grid as its forces are.
  const double spacing = vessels_[i].config().water_grid_m;
  if (!(spacing > 0.0)) {
    accumulators_[i].add_step(vessels_[i].config().hull, vessels_[i].pose(), water, kFleetStep_s);
    return;
  }
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const glm::dvec3& v : hull_vertices(i)) {
    x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
  }
  const GriddedWater grid(water, x0 - spacing, y0 - spacing, x1 + spacing, y1 + spacing, spacing);
  accumulators_[i].add_step(vessels_[i].config().hull, vessels_[i].pose(), grid, kFleetStep_s);
}

// The particles move a step; every launch interval the volume each hull swept launches new ones.
void Fleet::step_wakes() {
  wakes_->step(kFleetStep_s);
  if (foam_) foam_->step(kFleetStep_s);
  const auto interval = std::max<long long>(
      1, std::llround(wake_config_->launch_interval_s / kFleetStep_s));
  if ((steps_ + 1) % interval != 0) return;
  if (foam_) lay_foam();
  std::vector<wake::WakeSource> sources;
  for (std::size_t i = 0; i < vessels_.size(); ++i) {
    for (const wake::WakeSource& s : accumulators_[i].take(static_cast<int>(i), lengths_[i])) sources.push_back(s);
  }
  wakes_->launch(sources);
}

// Every launch interval: foam where the particles broke since the last, and at each stern.
void Fleet::lay_foam() {
  for (const wake::Breaking& b : wakes_->take_breaking()) foam_->add_breaking(b);
  for (std::size_t i = 0; i < vessels_.size(); ++i) {
    const HullPose pose = vessels_[i].pose();
    const glm::dvec3 stern = pose.origin + pose.orientation * glm::dvec3(sterns_[i], 0.0, 0.0);
    const glm::dvec3& v = vessels_[i].state().velocity;
    const glm::dvec2 from = last_sterns_.at(i).value_or(glm::dvec2(stern.x, stern.y));
    foam_->add_trail(from.x, from.y, stern.x, stern.y, std::hypot(v.x, v.y), beams_[i], static_cast<int>(i));
    last_sterns_[i] = glm::dvec2(stern.x, stern.y);
  }
}

// The depth under each boat now, and the ocean at t: deep water and the bands those depths
// blend (only they are evaluated).
void Fleet::update_ocean(double t) {
  std::vector<int> bands;
  for (std::size_t i = 0; i < vessels_.size(); ++i) {
    const glm::dvec3& at = vessels_[i].state().position;
    depths_[i] = depth_ ? depth_(at.x, at.y) : ocean::kDeep;
    const ocean::BandWeights w = ocean_->band_weights(depths_[i]);
    for (int k = 0; k < 2; ++k) {
      if (w.weight[static_cast<std::size_t>(k)] > 0.0) bands.push_back(w.band[static_cast<std::size_t>(k)]);
    }
  }
  ocean_->update(t, bands);
}

std::vector<glm::dvec3> Fleet::hull_vertices(std::size_t i) const {
  const Vessel& boat = vessels_.at(i);
  const HullPose pose = boat.pose();
  std::vector<glm::dvec3> out;
  out.reserve(boat.config().hull.vertices.size());
  for (const glm::dvec3& v : boat.config().hull.vertices) out.push_back(pose.origin + pose.orientation * v);
  return out;
}

}  // namespace littoral::vessel
