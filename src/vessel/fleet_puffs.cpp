#include "vessel/fleet_puffs.hpp"

#include "core/counter_rng.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace littoral::vessel {
namespace {

constexpr double kGravity = 9.80665;
constexpr double kSeawaterDensity = 1025.0;
constexpr std::uint64_t kPuffStream = 0x707566662d6c6175ULL;  // "puff-lau"
// The sources' numbers in the random key.
constexpr std::uint64_t kPlumeSource = 1ULL << 40, kBowSource = 2ULL << 40, kSternSource = 3ULL << 40,
                        kFreeSource = 4ULL << 40;
constexpr double kNoFloor = -std::numeric_limits<double>::max();

// How far past its threshold a Froude number is, 0 at it and 1 at twice it.
double onset(double froude, double threshold) { return std::clamp((froude - threshold) / threshold, 0.0, 1.0); }

glm::dvec3 horizontal_unit(const glm::dvec3& v) {
  const double n = std::hypot(v.x, v.y);
  return n > 0.0 ? glm::dvec3(v.x / n, v.y / n, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
}

// A point fixed to the hull: where it is and how fast it moves (rigid body).
struct HullPoint {
  glm::dvec3 position{0.0}, velocity{0.0};
};

HullPoint hull_point(const Vessel& boat, const glm::dvec3& body) {
  const HullPose pose = boat.pose();
  const VesselState& s = boat.state();
  const glm::dvec3 where = pose.origin + pose.orientation * body;
  const glm::dvec3 omega = s.orientation * s.angular_velocity;
  return {where, s.velocity + glm::cross(omega, where - s.position)};
}

}  // namespace

emitters::PuffProperties SprayConfig::spray_puff() {
  emitters::PuffProperties p;
  p.kind = emitters::PuffKind::kSpray;
  p.radius_m = 0.25;
  p.growth_mps = 0.4;
  p.life_s = 3.0;
  p.cooling_s = 0.0;
  p.emissivity = 0.95;
  p.optical_depth = 1.5;
  p.albedo = {0.9, 0.9, 0.9};
  p.laser_reflectance = 0.10;
  p.drag_s = 6.0 / kGravity;
  p.buoyant = false;
  return p;
}

FleetPuffs::FleetPuffs(const Fleet* fleet, std::vector<emitters::EmitterConfig> free_emitters,
                       const std::optional<SprayConfig>& spray, std::size_t max_particles,
                       const glm::dvec3& wind_mps, double air_temperature_k, double sea_temperature_k,
                       double start_time_s, std::uint64_t seed, SeaLevelAt sea_level)
    : fleet_(fleet), free_(std::move(free_emitters)), spray_(spray), start_s_(start_time_s), seed_(seed),
      sea_level_(std::move(sea_level)), cloud_(max_particles, wind_mps, air_temperature_k) {
  for (const emitters::EmitterConfig& e : free_) free_kinds_.push_back(cloud_.add_kind(e.puff));
  if (spray_ && spray_->enabled) {
    emitters::PuffProperties droplets = spray_->puff;
    droplets.temperature_k = sea_temperature_k;
    spray_kind_ = cloud_.add_kind(droplets);
  }
  const std::size_t boats = fleet_ ? fleet_->size() : 0;
  boats_.resize(boats);
  spray_launched_.assign(boats, 0);
  for (std::size_t i = 0; i < boats; ++i) {
    for (const emitters::EmitterConfig& plume : fleet_->config(i).plumes) {
      boats_[i].plume_kinds.push_back(cloud_.add_kind(plume.puff));
    }
  }
}

void FleetPuffs::reset() {
  cloud_.clear();
  for (BoatSources& b : boats_) b.bow_due = b.stern_due = 0.0, b.bow_count = b.stern_count = 0;
  std::fill(spray_launched_.begin(), spray_launched_.end(), 0);
}

glm::dvec3 FleetPuffs::jitter(std::uint64_t source, std::uint64_t index, const glm::dvec3& v,
                              double spread) const {
  const RandomKey key{seed_, kPuffStream, source, index, 0};
  const auto [a, b] = random_normal_pair(key, 0);
  const auto [c, unused] = random_normal_pair(key, 1);
  (void)unused;
  return v + spread * glm::length(v) * glm::dvec3(a, b, c);
}

void FleetPuffs::step(double t0_s, double t1_s) {
  for (std::size_t i = 0; i < boats_.size(); ++i) {
    launch_plumes(i, t0_s, t1_s);
    if (spray_kind_ >= 0) launch_spray(i, t0_s, t1_s);
  }
  launch_free(t0_s, t1_s);
  cloud_.retire(t1_s);
}

void FleetPuffs::launch_plumes(std::size_t i, double t0_s, double t1_s) {
  const Vessel& boat = fleet_->vessel(i);
  const glm::dquat turn = boat.pose().orientation;
  const auto& plumes = fleet_->config(i).plumes;
  for (std::size_t j = 0; j < plumes.size(); ++j) {
    const emitters::EmitterConfig& e = plumes[j];
    const HullPoint mount = hull_point(boat, e.position_m);
    const auto [first, last] = emitters::emission_indices(e.rate_hz, start_s_, 0.0, t0_s, t1_s);
    for (long long k = first; k < last; ++k) {
      const double birth = start_s_ + static_cast<double>(k) / e.rate_hz;
      const std::uint64_t source = kPlumeSource | (i << 16) | j;
      const glm::dvec3 launch = mount.velocity + turn * jitter(source, static_cast<std::uint64_t>(k),
                                                               e.velocity_mps, e.spread);
      cloud_.emit(boats_[i].plume_kinds[j], birth, mount.position - mount.velocity * (t1_s - birth), launch,
                  kNoFloor, static_cast<int>(i));
    }
  }
}

// Bow spray (by the length Froude number, and while the bow slams) and a planing hull's rooster
// tail (by the volume Froude number), n puffs spread evenly over the step.
void FleetPuffs::launch_spray(std::size_t i, double t0_s, double t1_s) {
  const Vessel& boat = fleet_->vessel(i);
  const VesselState& s = boat.state();
  BoatSources& sources = boats_[i];
  const double dt = t1_s - t0_s;
  const double beam = fleet_->beam_m(i), length = fleet_->length_m(i), stern_x = fleet_->stern_x_m(i);
  const WaterState at_cg = fleet_->water_at(i, s.position.x, s.position.y);
  const double speed = std::hypot(s.velocity.x - at_cg.velocity.x, s.velocity.y - at_cg.velocity.y);
  const glm::dvec3 ahead = horizontal_unit(boat.pose().orientation * glm::dvec3(1.0, 0.0, 0.0));
  const glm::dvec3 port{-ahead.y, ahead.x, 0.0};
  const glm::dvec3 drift{0.5 * s.velocity.x, 0.5 * s.velocity.y, 0.0};
  const auto launch = [&](std::uint64_t source, std::uint64_t& count, double& due, double rate,
                          const HullPoint& from, double floor, const auto& velocity_of) {
    due += rate * dt;
    const auto n = static_cast<long long>(std::floor(due));
    due -= static_cast<double>(n);
    for (long long m = 0; m < n; ++m) {
      const std::uint64_t index = count++;
      const double birth = t0_s + (static_cast<double>(m) + 0.5) / static_cast<double>(n) * dt;
      const auto [offset, v] = velocity_of(index);
      cloud_.emit(spray_kind_, birth, from.position + offset - from.velocity * (t1_s - birth),
                  jitter(source | i, index, v, 0.25), floor, static_cast<int>(i));
      ++spray_launched_[i];
    }
  };
  // The bow.
  const HullPoint bow = hull_point(boat, {stern_x + length, 0.0, 0.0});
  const WaterState at_bow = fleet_->water_at(i, bow.position.x, bow.position.y);
  const double into_water = at_bow.velocity.z - bow.velocity.z;  // > 0: the bow comes down
  const bool slamming = into_water > spray_->impact_mps && bow.position.z < at_bow.height_m + 0.1 * length;
  const double sweep = speed * onset(speed / std::sqrt(kGravity * length), spray_->bow_froude) +
                       (slamming ? into_water : 0.0);
  launch(kBowSource, sources.bow_count, sources.bow_due, spray_->density_per_m2 * beam * sweep, bow,
         at_bow.height_m, [&](std::uint64_t index) {
           const double side = index % 2 == 0 ? 1.0 : -1.0;
           return std::pair{port * (side * 0.25 * beam), drift + sweep * (0.35 * side * port + glm::dvec3(0.0, 0.0, 0.45))};
         });
  // The transom of a planing hull.
  if (fleet_->config(i).hull != HullShape::kPlaning) return;
  const double volume = boat.config().mass_kg / kSeawaterDensity;
  const double planing = onset(speed / std::sqrt(kGravity * std::cbrt(volume)), spray_->planing_froude);
  const HullPoint transom = hull_point(boat, {stern_x, 0.0, 0.0});
  const double floor = fleet_->water_at(i, transom.position.x, transom.position.y).height_m;
  launch(kSternSource, sources.stern_count, sources.stern_due, spray_->density_per_m2 * beam * speed * planing,
         transom, floor, [&](std::uint64_t) {
           return std::pair{glm::dvec3(0.0), 0.4 * drift + glm::dvec3(0.0, 0.0, 0.7 * speed * planing)};
         });
}

void FleetPuffs::launch_free(double t0_s, double t1_s) {
  for (std::size_t j = 0; j < free_.size(); ++j) {
    const emitters::EmitterConfig& e = free_[j];
    const auto [first, last] = emitters::emission_indices(e.rate_hz, start_s_ + e.start_s, e.duration_s, t0_s, t1_s);
    const glm::dvec3 where{e.position_m.x, e.position_m.y,
                           e.position_m.z + (sea_level_ ? sea_level_(e.position_m.x, e.position_m.y) : 0.0)};
    for (long long k = first; k < last; ++k) {
      const double birth = start_s_ + e.start_s + static_cast<double>(k) / e.rate_hz;
      cloud_.emit(free_kinds_[j], birth, where,
                  jitter(kFreeSource | j, static_cast<std::uint64_t>(k), e.velocity_mps, e.spread), kNoFloor, -1);
    }
  }
}

}  // namespace littoral::vessel
