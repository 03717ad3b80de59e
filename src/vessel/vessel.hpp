#pragma once
// A boat: a rigid body with six degrees of freedom (position of the centre of gravity, a unit
// quaternion for the orientation) moved by gravity, the hull forces of hull_forces.hpp and a
// stern thruster. Integration: kick-drift-kick leapfrog (velocity Verlet,
// second order, symplectic for the conservative forces; one force evaluation a sub-step), in
// sub-steps chosen from the stiffness before each one:
//   h <= 0.2 / omega_max, omega_max the largest of the heave, roll and pitch natural
//        frequencies bounded from the hull's extent (waterplane area L B, second moments
//        L B^3 / 12 and B L^3 / 12), and
//   h <= 0.5 / rate, rate = 2 |F_drag| / (m |v|), the linearised rate of the quadratic drag
//        (and its rotational counterpart) at the last evaluation;
// and a drag kick never exceeds the velocity it damps (it can stop the body, not throw it
// back), so an impact from a 5 m drop stays bounded. Each step() starts with a fresh evaluation
// (the water and the thruster may have changed since the last); with water_grid_m the step's
// water is sampled once on a grid and interpolated (gridded_water.hpp). A 2 kg, 0.5 m box and a 100 m
// ship are both stable at a 1/30 s frame step. Added mass is a constant addition to the inertia
// in the body frame (never a force proportional to the acceleration, which is what blows up for
// light hulls). Deterministic: the same inputs give the same trajectory, bit for bit.

#include "vessel/hull.hpp"
#include "vessel/hull_forces.hpp"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

namespace littoral::vessel {

struct Thruster {
  glm::dvec3 position_body{0.0};  // at the stern, below the waterline
  double max_thrust_n = 0.0;
  double throttle = 0.0;          // [-1, 1]
  double rudder_rad = 0.0;        // horizontal deflection (positive turns the thrust to port)
  double trim_rad = 0.0;          // vertical deflection (positive points the thrust up)
};

struct VesselConfig {
  HullMesh hull;                       // body frame
  double mass_kg = 0.0;
  glm::dvec3 cog_body{0.0};
  glm::dmat3 inertia_body{0.0};        // about the centre of gravity, body axes
  glm::dvec3 added_mass_kg{0.0};       // surge, sway, heave
  glm::dvec3 added_inertia_kg_m2{0.0};  // roll, pitch, yaw
  DragCoefficients drag;
  bool damping = true;                 // false: no drag (energy conservation checks)
  Thruster thruster;
  WaterProperties water;
  // > 0: each step samples the water once on a grid of this spacing over the footprint the hull
  // can reach in the step and interpolates it per vertex (gridded_water.hpp); 0: the water is
  // queried at every vertex for every force evaluation.
  double water_grid_m = 0.0;
};

struct VesselState {
  glm::dvec3 position{0.0};             // centre of gravity, scene frame
  glm::dquat orientation{1, 0, 0, 0};   // body to scene
  glm::dvec3 velocity{0.0};             // scene frame
  glm::dvec3 angular_velocity{0.0};     // body frame
};

// The inertia of the hull's solid scaled to `mass_kg` (uniform density), about its centroid.
glm::dmat3 uniform_inertia(const HullMesh& hull, double mass_kg);
// A diagonal inertia from radii of gyration about roll, pitch and yaw.
glm::dmat3 gyration_inertia(double mass_kg, const glm::dvec3& radii_m);

class Vessel {
 public:
  // Throws DataError for a hull that is not watertight or a non-positive mass or inertia.
  Vessel(VesselConfig config, const VesselState& initial);

  // Advances by dt (any positive step: it is divided into stable sub-steps).
  void step(double dt_s, const WaterSurface& water);

  const VesselState& state() const { return state_; }
  VesselState& state() { return state_; }
  const VesselConfig& config() const { return config_; }
  Thruster& thruster() { return config_.thruster; }
  int last_substeps() const { return last_substeps_; }
  const HullForces& last_forces() const { return forces_; }
  HullPose pose() const;
  // Heave, roll and pitch natural frequencies bounded from the hull's extent (rad/s).
  glm::dvec3 stiffness_frequencies() const { return omega_; }

  // Kinetic plus potential energy in calm water at `level` (gravity and buoyancy, the latter
  // -rho g integral of (z - level) over the displaced volume), J.
  double calm_water_energy(double level_m = 0.0) const;

 private:
  struct Acceleration {
    glm::dvec3 linear{0.0};        // scene frame, drag included
    glm::dvec3 angular{0.0};       // body frame, drag included
    glm::dvec3 drag_linear{0.0};
    glm::dvec3 drag_angular{0.0};
    double drag_rate = 0.0;        // 1/s
  };
  void advance(double dt_s, const WaterSurface& water);
  // The scene-frame box (x0, y0, x1, y1) the hull can reach within dt.
  glm::dvec4 reach(double dt_s) const;
  Wrench total_wrench(const WaterSurface& water);
  Acceleration accelerate(const WaterSurface& water);
  void kick(double h, const Acceleration& a);

  VesselConfig config_;
  VesselState state_;
  glm::dvec3 omega_{0.0};
  glm::dvec3 body_lo_{0.0}, body_hi_{0.0};  // the hull's bounding box, body frame
  glm::dvec3 mass_body_{0.0};     // m + added mass, body axes
  glm::dmat3 inertia_eff_{0.0};   // inertia + added inertia
  glm::dmat3 inertia_inv_{0.0};
  HullForces forces_;
  int last_substeps_ = 0;
};

}  // namespace littoral::vessel
