#pragma once
// What a hull displaces, as the wake's sources (wake/wave_particles.hpp; docs/design.md, "Wakes
// and surface effects"): each immersed facet (clipped at the water surface as in
// hull_forces.hpp) sweeps dV = A (v_rel . n) dt over a step, positive where it moves into the
// water, v_rel its velocity relative to the water's. The volumes are gathered in four bins, port
// and starboard (by the facet normal's side in the body frame) times pushing and trailing, each
// at its |dV|-weighted centre with its |dV|-weighted horizontal relative velocity; over a hull
// moving level in calm water the pushing volume is the trailing volume (what the bow pushes
// aside the stern fills). Plain C++.

#include "vessel/hull.hpp"
#include "vessel/hull_forces.hpp"
#include "vessel/water_surface.hpp"
#include "wake/wave_particles.hpp"

#include <array>
#include <vector>

namespace littoral::vessel {

class WakeAccumulator {
 public:
  // Adds the volume the hull at `pose` sweeps over dt on `water`.
  void add_step(const HullMesh& hull, const HullPose& pose, const WaterSurface& water, double dt_s);
  // The bins gathered since the last take() as sources of boat `owner` (empty bins left out),
  // and a fresh start. `rest_wavelength_m`: the ring a hull at rest launches (its length).
  std::vector<wake::WakeSource> take(int owner, double rest_wavelength_m);
  // Signed and absolute volume swept since construction.
  double swept_m3() const { return swept_m3_; }
  double swept_abs_m3() const { return swept_abs_m3_; }

 private:
  struct Bin {
    double volume = 0.0, weight = 0.0;  // sum of dV, of |dV|
    double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;  // |dV|-weighted sums
  };
  std::array<Bin, 4> bins_{};  // port push, port trail, starboard push, starboard trail
  double port_x_ = 0.0, port_y_ = 1.0;  // the boat's port side at the last step, horizontal
  double swept_m3_ = 0.0, swept_abs_m3_ = 0.0;
};

}  // namespace littoral::vessel
