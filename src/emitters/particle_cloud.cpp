#include "emitters/particle_cloud.hpp"

#include "core/check.hpp"

#include <algorithm>
#include <cmath>

namespace littoral::emitters {
namespace {

constexpr double kGravity = 9.80665;
// Emission times within this many periods of an interval's end count as inside it (float noise).
constexpr double kTimeTolerance = 1e-9;
// A puff fades out over the last fifth of its life instead of vanishing.
constexpr double kFadeFraction = 0.2;
// Spray is launched at its floor: it dies below it only once it has had time to rise.
constexpr double kSprayGrace_s = 0.1;

}  // namespace

std::pair<long long, long long> emission_indices(double rate_hz, double start_s, double duration_s,
                                                 double t0_s, double t1_s) {
  if (!(rate_hz > 0.0) || !(t1_s > t0_s)) return {0, 0};
  const auto index_at = [&](double t) {
    return static_cast<long long>(std::ceil((t - start_s) * rate_hz - kTimeTolerance));
  };
  long long first = std::max(0LL, index_at(t0_s));
  long long last = std::max(0LL, index_at(t1_s));
  if (duration_s > 0.0) {
    const auto end = static_cast<long long>(std::ceil(duration_s * rate_hz - kTimeTolerance));
    first = std::min(first, end);
    last = std::min(last, end);
  }
  return {first, last};
}

ParticleCloud::ParticleCloud(std::size_t max_particles, const glm::dvec3& wind_mps, double air_temperature_k)
    : max_particles_(max_particles), wind_(wind_mps), air_temperature_k_(air_temperature_k) {
  LITTORAL_CHECK(max_particles_ > 0 && air_temperature_k_ > 0.0, "a budget and an air temperature");
}

int ParticleCloud::add_kind(const PuffProperties& properties) {
  LITTORAL_CHECK(properties.drag_s > 0.0 && properties.life_s > 0.0 && properties.radius_m > 0.0,
                 "a puff with a drag time, a life and a size");
  kinds_.push_back(properties);
  return static_cast<int>(kinds_.size()) - 1;
}

void ParticleCloud::emit(int kind, double birth_s, const glm::dvec3& position_m,
                         const glm::dvec3& velocity_mps, double floor_m, int owner) {
  const PuffProperties& k = this->kind(kind);
  Particle p;
  p.birth_s = birth_s;
  p.birth_m = position_m;
  p.floor_m = floor_m;
  p.kind = kind;
  p.owner = owner;
  p.flight.velocity0_mps = velocity_mps;
  p.flight.wind_mps = wind_ * k.wind_drift;
  p.flight.drag_s = k.drag_s;
  if (k.kind == PuffKind::kSpray) {
    p.flight.acceleration_mps2 = {0.0, 0.0, -kGravity};
  } else if (k.buoyant && k.cooling_s > 0.0) {
    p.flight.buoyancy0_mps2 = kGravity * (k.temperature_k - air_temperature_k_) / air_temperature_k_;
    p.flight.buoyancy_s = k.cooling_s;
  }
  if (particles_.size() >= max_particles_) {
    particles_.pop_front();
    ++dropped_;
  }
  particles_.push_back(p);
}

bool ParticleCloud::alive(const Particle& p, double t_s) const {
  const double age = t_s - p.birth_s;
  if (age < 0.0 || age >= kinds_[static_cast<std::size_t>(p.kind)].life_s) return false;
  if (kinds_[static_cast<std::size_t>(p.kind)].kind != PuffKind::kSpray || age < kSprayGrace_s) return true;
  return p.birth_m.z + displacement(p.flight, age).z >= p.floor_m;
}

Puff ParticleCloud::at(const Particle& p, double age) const {
  const PuffProperties& k = kinds_[static_cast<std::size_t>(p.kind)];
  Puff puff;
  puff.position_m = p.birth_m + displacement(p.flight, age);
  puff.radius_m = k.radius_m + k.growth_mps * age;
  const double thinning = k.radius_m / puff.radius_m;
  const double fade = std::clamp((k.life_s - age) / (kFadeFraction * k.life_s), 0.0, 1.0);
  puff.optical_depth = k.optical_depth * thinning * thinning * fade;
  puff.temperature_k = k.cooling_s > 0.0
                           ? air_temperature_k_ + (k.temperature_k - air_temperature_k_) * std::exp(-age / k.cooling_s)
                           : k.temperature_k;
  puff.emissivity = k.emissivity_decay_s > 0.0 ? k.emissivity * std::exp(-age / k.emissivity_decay_s) : k.emissivity;
  puff.albedo = {k.albedo[0], k.albedo[1], k.albedo[2]};
  puff.laser_reflectance = k.laser_reflectance;
  puff.kind = k.kind;
  puff.owner = p.owner;
  return puff;
}

void ParticleCloud::retire(double t_s) {
  // Only those dead for good: a puff not yet born at t stays.
  std::erase_if(particles_, [&](const Particle& p) { return t_s >= p.birth_s && !alive(p, t_s); });
}

void ParticleCloud::clear() {
  particles_.clear();
  dropped_ = 0;
}

std::vector<Puff> ParticleCloud::puffs(double t_s) const {
  std::vector<Puff> out;
  out.reserve(particles_.size());
  for (const Particle& p : particles_) {
    if (alive(p, t_s)) out.push_back(at(p, t_s - p.birth_s));
  }
  return out;
}

std::size_t ParticleCloud::count(int owner, PuffKind kind) const {
  return static_cast<std::size_t>(std::count_if(particles_.begin(), particles_.end(), [&](const Particle& p) {
    return p.owner == owner && kinds_[static_cast<std::size_t>(p.kind)].kind == kind;
  }));
}

}  // namespace littoral::emitters
