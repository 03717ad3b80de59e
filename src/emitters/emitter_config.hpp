#pragma once
// What a particle emitter is (docs/scene-file.md, "[[boat.plume]]" and "[[emitter]]"; docs/design.md,
// "Spray and plumes"): where and how fast it launches billboard puffs, and what each puff is for
// every sensor — its size and growth, its optical depth (falling as the square of the radius it
// grew from: the column through a spreading puff keeps its matter), its temperature relaxing to
// the air's, the fraction of what it intercepts that it absorbs (its emissivity, Kirchhoff), its
// visual single-scattering albedo and its diffuse reflectance at the laser line. Plain data.

#include <glm/vec3.hpp>

#include <array>
#include <string>

namespace littoral::emitters {

enum class PuffKind { kSpray, kPlume };

struct PuffProperties {
  PuffKind kind = PuffKind::kPlume;
  double radius_m = 0.3;            // at birth
  double growth_mps = 0.25;         // the radius grows linearly with age
  double life_s = 20.0;
  double temperature_k = 450.0;     // at birth
  double cooling_s = 4.0;           // the excess over the air e-folds
  double emissivity = 0.6;          // at birth
  double emissivity_decay_s = 0.0;  // e-folding time of the emissivity; <= 0: constant
  double optical_depth = 1.0;       // through the centre at birth (gray: every band alike)
  std::array<double, 3> albedo{0.35, 0.35, 0.35};  // visual, single scattering
  double laser_reflectance = 0.02;  // a dense puff's diffuse reflectance at the laser line
  double drag_s = 1.0;              // the velocity relaxes to the wind's over this time
  double wind_drift = 1.0;          // the fraction of the wind the puffs relax to
  bool buoyant = true;              // hot puffs rise: g (T - T_air) / T_air
};

// [[boat.plume]] (body frame, velocities relative to the boat) or [[emitter]] (scene frame,
// z above the sea level; velocities in the scene frame).
struct EmitterConfig {
  std::string name;
  glm::dvec3 position_m{0.0};
  glm::dvec3 velocity_mps{0.0, 0.0, 3.0};
  double spread = 0.15;     // each launch velocity component ~ N(v, (spread |v|)^2)
  double rate_hz = 10.0;    // puffs a second
  double start_s = 0.0;     // [[emitter]]: after the scene's start
  double duration_s = 0.0;  // <= 0: for ever
  PuffProperties puff;
  int line = 0;             // of the table in the scene file, for errors
};

}  // namespace littoral::emitters
