#pragma once
// The fleet's spray and plumes, and the scene's free emitters (docs/design.md, "Spray and
// plumes"): after each physics step it launches billboard puffs into one particle cloud
// (emitters/particle_cloud.hpp) —
// - each boat's [[boat.plume]]s at their rates, from the mount's place and velocity on the hull
//   at the step (rigid-body point velocity, the launch velocity turned with the boat);
// - bow spray once the length Froude number U / sqrt(g L) passes `bow_froude` (reaching its full
//   rate at twice that), plus a burst while the bow slams into the water faster than
//   `impact_mps`; both at density x beam x the sweep speed (U, or the slamming speed) puffs a
//   second, thrown out to alternate sides and up;
// - for planing hulls, a rooster tail at the transom once the volume Froude number
//   U / sqrt(g V^(1/3)) passes `planing_froude` (full at twice it), thrown up behind the stern;
// - each [[emitter]] at its rate from its fixed place (flares: a start and a duration).
// Rates that are not a whole number of puffs a step carry their fraction to the next step; the
// randomness of each launch is keyed by (seed, source, puff number), so the cloud at any time is
// the same in any frame order or shard. Spray dies where it falls back to the water it left.
// Plain C++.

#include "emitters/emitter_config.hpp"
#include "emitters/particle_cloud.hpp"
#include "vessel/fleet.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace littoral::vessel {

struct SprayConfig {
  bool enabled = true;
  double bow_froude = 0.35;
  double planing_froude = 2.0;
  double impact_mps = 1.5;
  double density_per_m2 = 0.5;  // puffs per square metre of beam x sweep
  std::size_t max_particles = 100'000;  // the cloud's budget: spray and plumes together
  emitters::PuffProperties puff = spray_puff();

  // Water droplets for every sensor: white (albedo 0.9), opaque in the infrared but for their
  // Fresnel reflection (emissivity 0.95, at the sea's temperature), the foam's diffuse
  // reflectance at 1.064 um (0.10), falling at 6 m/s in still air (drops of about 2 mm, Gunn &
  // Kinzer 1949), 3 s at most.
  static emitters::PuffProperties spray_puff();
};

class FleetPuffs {
 public:
  // The still water's height at a scene-frame point (a free emitter's z is above it).
  using SeaLevelAt = std::function<double(double x_m, double y_m)>;

  // `fleet` may be null (free emitters only); `spray` none: no spray. `wind_mps` the air the puffs
  // drift in (scene frame), `sea_temperature_k` the spray's, `air_temperature_k` what plumes
  // cool to.
  FleetPuffs(const Fleet* fleet, std::vector<emitters::EmitterConfig> free_emitters,
             const std::optional<SprayConfig>& spray, std::size_t max_particles,
             const glm::dvec3& wind_mps, double air_temperature_k, double sea_temperature_k,
             double start_time_s, std::uint64_t seed, SeaLevelAt sea_level);

  // The launches of the step [t0, t1) that brought the fleet (if any) to t1; then the dead retire.
  void step(double t0_s, double t1_s);
  void reset();

  const emitters::ParticleCloud& cloud() const { return cloud_; }
  // Spray puffs launched by boat i since the start.
  std::uint64_t spray_launched(std::size_t i) const { return spray_launched_.at(i); }

 private:
  struct BoatSources {
    std::vector<int> plume_kinds;  // per [[boat.plume]], its kind in the cloud
    double bow_due = 0.0, stern_due = 0.0;  // fractional puffs carried over
    std::uint64_t bow_count = 0, stern_count = 0;
  };
  void launch_plumes(std::size_t boat, double t0_s, double t1_s);
  void launch_spray(std::size_t boat, double t0_s, double t1_s);
  void launch_free(double t0_s, double t1_s);
  glm::dvec3 jitter(std::uint64_t source, std::uint64_t index, const glm::dvec3& v, double spread) const;

  const Fleet* fleet_;
  std::vector<emitters::EmitterConfig> free_;
  std::vector<int> free_kinds_;
  std::optional<SprayConfig> spray_;
  int spray_kind_ = -1;
  double start_s_;
  std::uint64_t seed_;
  SeaLevelAt sea_level_;
  emitters::ParticleCloud cloud_;
  std::vector<BoatSources> boats_;
  std::vector<std::uint64_t> spray_launched_;
};

}  // namespace littoral::vessel
