#pragma once
// The flash ladar's passive background in its receiver's filter band (docs/design.md, "Flash
// ladar: passive background"): besides the laser's own return, a surface sends the sensor
//   L_sun  = E_sun T_sun cos(theta_s) f(s, v)                   (the signal model's, as before)
//   L_sky  = rho_d E_sky(n) / pi + k_s F(n . v) L_sky(mirror of v)
//   L_emit = eps B_filter(T),   eps = 1 - rho_d - k_s F(n . v)  (Kirchhoff at the line)
// per class of a splatted pixel (each at its region variation, laser_surface.hpp), with
// E_sky(n) the sky's irradiance on the normal (radiometry/sky_irradiance.hpp, precomputed once on
// a cube map over normals), T the class's apparent temperature at the sun's elevation plus its
// region's temperature variation (a boat's part: its own temperature) and B the Planck band
// integral over the filter. The sky: a user's map of in-band radiance, or the procedural clear
// sky of the air's band radiance (radiometry/sky_map.hpp) plus, by day, scattered sunlight L_d
// as a uniform upper hemisphere whose irradiance on a level surface, pi L_d, is the diffuse ratio
// times the direct sun's there (evaluated per frame and sample: E = pi L_d (1 + n_z) / 2 in
// closed form). Ground below the horizon is no source (a mirror ray that points down sees the low
// sky, as in the IR). The class temperatures follow the scene's sun. Plain C++.

#include "ladar/laser_surface.hpp"
#include "lcc/material_table.hpp"
#include "lcc/surface_blend.hpp"
#include "radiometry/sky_irradiance.hpp"
#include "radiometry/sky_map.hpp"

#include <glm/vec3.hpp>

#include <array>
#include <numbers>
#include <memory>
#include <vector>

namespace littoral::ladar {

struct BackgroundConditions {
  double air_temperature_k = 288.15;
  double sky_emissivity = 0.75;     // the thermal sky's cosine-weighted mean / B_filter(T_air)
  double sky_diffuse_ratio = 0.1;   // scattered daylight: diffuse / direct irradiance, level
  glm::dvec3 sun_direction_enu{0.0, 0.0, -1.0};   // for the classes' apparent temperatures
  std::shared_ptr<const radiometry::SkyMap> sky;  // a user's map: replaces the two above
  int irradiance_size = 8;          // texels a side of the normals' cube map
};

// The passive radiance by source, W m^-2 sr^-1 leaving the surface (or, once the signal model
// has applied the path and the pixel, W/m^2 at the aperture).
struct PassiveTerms {
  double sun = 0.0;
  double sky = 0.0;
  double emission = 0.0;
  double path = 0.0;  // the atmosphere's own radiance along the path

  double total() const { return sun + sky + emission + path; }
  PassiveTerms& operator+=(const PassiveTerms& o) {
    sun += o.sun, sky += o.sky, emission += o.emission, path += o.path;
    return *this;
  }
};

class PassiveBackground {
 public:
  // The filter band [lo_m, hi_m].
  PassiveBackground(const lcc::MaterialTable& table, double lo_m, double hi_m,
                    const BackgroundConditions& conditions);

  // L_d for the sun's direct in-band irradiance on a level surface (0 with a user's map).
  double daylight_radiance(double level_sun_w_m2) const {
    return diffuse_ratio_ * level_sun_w_m2 / std::numbers::pi;
  }
  // L_sky and L_emit of a surface of unit `normal` seen along unit `direction` (from the sensor)
  // under scattered daylight of radiance `daylight`.
  void add_surface(const LaserSurfaces& surfaces, const lcc::SurfaceBlend& blend,
                   const glm::dvec3& normal, const glm::dvec3& direction, double daylight,
                   PassiveTerms& out) const;

  double sky_radiance(const glm::dvec3& direction, double daylight = 0.0) const {
    return sky_->at(direction) + (direction.z > 0.0 ? daylight : 0.0);
  }
  double sky_irradiance(const glm::dvec3& normal, double daylight = 0.0) const {
    return irradiance_.at(normal) + std::numbers::pi * daylight * 0.5 * (1.0 + normal.z);
  }
  double air_radiance() const { return air_radiance_; }  // B_filter(T_air)
  double band_radiance(double temperature_k) const;       // B_filter(T)

 private:
  struct ClassEmission {
    std::array<double, 5> planck{};  // B(T + c v) at v = -1, -1/2, 0, 1/2, 1
    double contrast_k = 0.0;
    bool present = false;  // a row of the material table
  };
  // eps B(T) of a class at its region variation, or at its own temperature where that is > 0.
  double emitted(int class_code, double variation, double temperature_k, double emissivity) const;

  double lo_m_, hi_m_;
  double air_radiance_;
  double diffuse_ratio_;
  std::shared_ptr<const radiometry::SkyMap> sky_;
  radiometry::SkyIrradiance irradiance_;
  std::vector<ClassEmission> classes_;  // by class code
  ClassEmission default_;               // bare soil's, for terrain without a class
};

}  // namespace littoral::ladar
