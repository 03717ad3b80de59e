#include "emitters/flight.hpp"

#include <cmath>

namespace littoral::emitters {
namespace {

// Below this |c| t the buoyancy's two exponentials are one to machine precision: the limit c = 0.
constexpr double kMergedRates = 1e-6;

struct BuoyancyTerms {
  double k = 0.0;           // K(t): the buoyancy's share of u_z
  double integral_k = 0.0;  // its integral from 0 to t
};

BuoyancyTerms buoyancy_terms(const Flight& f, double t) {
  if (f.buoyancy0_mps2 == 0.0 || !(f.buoyancy_s > 0.0)) return {};
  const double tau = f.drag_s, tau_b = f.buoyancy_s;
  const double c = 1.0 / tau - 1.0 / tau_b;
  const double decay = std::exp(-t / tau);
  if (std::abs(c) * t < kMergedRates) {
    return {t * decay, tau * tau * (1.0 - decay * (1.0 + t / tau))};
  }
  const double decay_b = std::exp(-t / tau_b);
  return {(decay_b - decay) / c, (-tau_b * std::expm1(-t / tau_b) + tau * std::expm1(-t / tau)) / c};
}

}  // namespace

glm::dvec3 displacement(const Flight& f, double t_s) {
  const glm::dvec3 terminal = f.wind_mps + f.acceleration_mps2 * f.drag_s;
  const glm::dvec3 u0 = f.velocity0_mps - terminal;
  glm::dvec3 x = terminal * t_s - u0 * (f.drag_s * std::expm1(-t_s / f.drag_s));
  x.z += f.buoyancy0_mps2 * buoyancy_terms(f, t_s).integral_k;
  return x;
}

glm::dvec3 velocity(const Flight& f, double t_s) {
  const glm::dvec3 terminal = f.wind_mps + f.acceleration_mps2 * f.drag_s;
  glm::dvec3 v = terminal + (f.velocity0_mps - terminal) * std::exp(-t_s / f.drag_s);
  v.z += f.buoyancy0_mps2 * buoyancy_terms(f, t_s).k;
  return v;
}

}  // namespace littoral::emitters
