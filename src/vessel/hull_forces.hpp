#pragma once
// Forces on a faceted hull from the water (docs/design.md "Boats"). Each facet is
// clipped at the water surface (the surface height taken at its vertices, linear between); on
// the immersed part:
//   hydrostatic  dF = -rho g d n dA, d the depth below the surface (linear over the facet), at
//                its centre of pressure (closed form for a linear pressure on a triangle);
//   drag         pressure drag -1/2 rho C_p A (v_n)^2 n where the facet moves into the water
//                (v_n = v_rel . n > 0), suction +1/2 rho C_s A (v_n)^2 n where it moves away, and
//                skin friction -1/2 rho C_f A |v_t| v_t along it: quadratic in the facet's
//                velocity relative to the water's (the surface velocity), so an inclined facet
//                gives lift as well as drag.
// Forces in the scene frame, torques about the centre of gravity. Degenerate facets (zero area)
// contribute nothing. Plain C++.

#include "vessel/hull.hpp"
#include "vessel/water_surface.hpp"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace littoral::vessel {

struct DragCoefficients {
  double pressure = 1.0;   // C_p
  double suction = 0.5;    // C_s
  double friction = 0.01;  // C_f
};

struct HullPose {
  glm::dvec3 origin{0.0};          // the body frame's origin in the scene frame
  glm::dquat orientation{1, 0, 0, 0};  // body to scene
  glm::dvec3 cog{0.0};             // centre of gravity, scene frame
  glm::dvec3 velocity{0.0};        // of the centre of gravity
  glm::dvec3 angular_velocity{0.0};  // scene frame
};

struct Wrench {
  glm::dvec3 force{0.0};
  glm::dvec3 torque{0.0};  // about the centre of gravity
  Wrench& operator+=(const Wrench& other) {
    force += other.force;
    torque += other.torque;
    return *this;
  }
};

struct HullForces {
  Wrench hydrostatic;
  Wrench drag;
  double immersed_area_m2 = 0.0;
  // Calm-water diagnostics (exact when the surface is flat): the displaced volume and the
  // integral of (z - surface) over it, from the divergence theorem on the immersed facets.
  double displaced_volume_m3 = 0.0;
  double displaced_z_moment_m4 = 0.0;
};

struct WaterProperties {
  double density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.80665;
};

HullForces hull_forces(const HullMesh& hull, const HullPose& pose, const WaterSurface& water,
                       const WaterProperties& properties, const DragCoefficients& drag,
                       bool with_drag);

}  // namespace littoral::vessel
