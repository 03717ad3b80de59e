#pragma once
// The one interface through which boats see the water (docs/design.md, "Dependencies point down"):
// the height of the total instantaneous surface (the waves, plus the wakes in the fleet:
// docs/design.md, "Wakes and surface effects") and the water's velocity at a horizontal position
// of the scene frame. Calm water here; the FFT ocean adapts to it in ocean_water.hpp.

#include <glm/vec3.hpp>

namespace littoral::vessel {

struct WaterState {
  double height_m = 0.0;          // of the surface, in the scene frame's z
  glm::dvec3 velocity{0.0};       // of the water at the surface, m/s
};

class WaterSurface {
 public:
  virtual ~WaterSurface() = default;
  virtual WaterState at(double x_m, double y_m) const = 0;
};

class CalmWater final : public WaterSurface {
 public:
  explicit CalmWater(double level_m = 0.0) : level_m_(level_m) {}
  WaterState at(double, double) const override { return {level_m_, glm::dvec3(0.0)}; }
  double level_m() const { return level_m_; }

 private:
  double level_m_;
};

}  // namespace littoral::vessel
