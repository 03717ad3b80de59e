#pragma once
// The live billboard puffs of a scene — spray droplets and plume puffs (docs/design.md, "Spray and
// plumes"): each is born at a time and place with a launch velocity and flies in closed form
// (emitters/flight.hpp) in the wind, so its state at any time is a formula of its birth; it grows,
// thins as its radius squared, cools towards the air and dies at the end of its life or, spray,
// where it falls back to the water it left. The cloud is filled from the scene's start on the
// world's fixed step (emission times k / rate: emission_indices), so every frame, order and shard
// sees the same puffs. A budget bounds it, dropping the oldest first (the faintest of a plume).
// Plain C++.

#include "emitters/emitter_config.hpp"
#include "emitters/flight.hpp"

#include <glm/vec3.hpp>

#include <cstddef>
#include <deque>
#include <utility>
#include <vector>

namespace littoral::emitters {

// A puff at one time, as the passes draw it (scene frame).
struct Puff {
  glm::dvec3 position_m{0.0};
  double radius_m = 0.0;
  double optical_depth = 0.0;  // through the centre
  double temperature_k = 0.0;
  double emissivity = 0.0;
  glm::dvec3 albedo{0.0};
  double laser_reflectance = 0.0;
  PuffKind kind = PuffKind::kPlume;
  int owner = -1;              // the boat that emitted it; -1: a free emitter
};

// The indices k of the emissions k / rate_hz (from `start_s`, for `duration_s` if > 0) that fall
// in [t0, t1): [first, last).
std::pair<long long, long long> emission_indices(double rate_hz, double start_s, double duration_s,
                                                 double t0_s, double t1_s);

class ParticleCloud {
 public:
  // `wind_mps`: the air at the puffs' height (scene frame); `air_temperature_k` what they cool to.
  ParticleCloud(std::size_t max_particles, const glm::dvec3& wind_mps, double air_temperature_k);

  // A kind of puff; returns its index for emit().
  int add_kind(const PuffProperties& properties);
  const PuffProperties& kind(int index) const { return kinds_.at(static_cast<std::size_t>(index)); }

  // A puff of `kind` born at `birth_s` at `position_m` with `velocity_mps` (scene frame);
  // spray dies once it falls below `floor_m` (the water it left).
  void emit(int kind, double birth_s, const glm::dvec3& position_m, const glm::dvec3& velocity_mps,
            double floor_m, int owner);
  // Drops the puffs dead at `t_s`.
  void retire(double t_s);
  void clear();

  // The puffs alive at `t_s` (not before their birth), oldest first.
  std::vector<Puff> puffs(double t_s) const;
  std::size_t size() const { return particles_.size(); }
  std::size_t count(int owner, PuffKind kind) const;
  std::size_t max_particles() const { return max_particles_; }
  // Puffs dropped to keep within the budget, since the start.
  std::size_t dropped() const { return dropped_; }
  bool budget_bound() const { return dropped_ > 0; }

 private:
  struct Particle {
    double birth_s = 0.0;
    glm::dvec3 birth_m{0.0};
    Flight flight;
    double floor_m = 0.0;
    int kind = 0;
    int owner = -1;
  };
  bool alive(const Particle& p, double t_s) const;
  Puff at(const Particle& p, double age_s) const;

  std::size_t max_particles_;
  glm::dvec3 wind_;
  double air_temperature_k_;
  std::vector<PuffProperties> kinds_;
  std::deque<Particle> particles_;  // by birth
  std::size_t dropped_ = 0;
};

}  // namespace littoral::emitters
