#pragma once
// The FFT ocean (ocean/ocean_surface.hpp) as the surface boats float on: the displaced-surface
// height and the orbital velocity of the water under a horizontal position, by the ocean's own
// physics query (the same surface the renderer draws), above a still-water level. The caller
// advances the ocean (OceanSurface::update) and the boats see it at that time. Depth for the
// depth bands comes from a function of position (deep water by default).

#include "ocean/ocean_surface.hpp"
#include "vessel/water_surface.hpp"

#include <functional>

namespace littoral::vessel {

class OceanWater final : public WaterSurface {
 public:
  using Depth = std::function<double(double x_m, double y_m)>;

  // `ocean` must outlive this.
  explicit OceanWater(const ocean::OceanSurface& ocean, double still_level_m = 0.0, Depth depth = {})
      : ocean_(&ocean), level_m_(still_level_m), depth_(std::move(depth)) {}

  WaterState at(double x_m, double y_m) const override {
    const double depth = depth_ ? depth_(x_m, y_m) : ocean::kDeep;
    const ocean::SurfaceSample s = ocean_->sample(ocean::WaterPoint{x_m, y_m, depth});
    return {level_m_ + s.height_m, glm::dvec3(s.velocity_mps[0], s.velocity_mps[1], s.velocity_mps[2])};
  }

 private:
  const ocean::OceanSurface* ocean_;
  double level_m_;
  Depth depth_;
};

}  // namespace littoral::vessel
