#pragma once
// A billboard particle's flight in closed form (docs/design.md, "Spray and plumes"): its velocity
// relaxes to the air's with a drag time tau (Stokes-like linear drag, the regime of droplets and
// soot puffs small enough to follow the wind), under a constant acceleration a (gravity for spray
// droplets) and a buoyancy b0 e^(-t / tau_b) upwards (a hot puff's g (T - T_air) / T_air, fading
// as its excess temperature does):
//   dv/dt = (w - v) / tau + a + b0 e^(-t / tau_b) z.
// With u = v - w - a tau, u(t) = u0 e^(-t/tau) + b0 z K(t), K(t) = (e^(-t/tau_b) - e^(-t/tau)) / c,
// c = 1/tau - 1/tau_b (t e^(-t/tau) at c = 0), so the state at any age is a formula of the birth
// state: no integration, and the same puff at any frame in any order. The terminal velocity is
// w + a tau (a droplet's fall speed g tau in still air). Plain C++.

#include <glm/vec3.hpp>

namespace littoral::emitters {

struct Flight {
  glm::dvec3 velocity0_mps{0.0};  // at birth
  glm::dvec3 wind_mps{0.0};       // the air the particle relaxes to
  double drag_s = 1.0;            // > 0
  glm::dvec3 acceleration_mps2{0.0};
  double buoyancy0_mps2 = 0.0;    // upwards, at birth
  double buoyancy_s = 0.0;        // its e-folding time; <= 0: none
};

// Displacement from the birth point and velocity at age t >= 0.
glm::dvec3 displacement(const Flight& flight, double t_s);
glm::dvec3 velocity(const Flight& flight, double t_s);

}  // namespace littoral::emitters
