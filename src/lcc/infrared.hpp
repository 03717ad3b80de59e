#pragma once
// In-band infrared radiance of the land: switching to a band converts every
// material class's apparent temperature and emissivity to in-band radiance once (Planck band
// integral, lcc/material_table.hpp), then each pixel of the G-buffer (range, normal, class) gets
//   L = tau(R) [eps B(T) + (1 - eps) (L_sky + E_sun tau_sun cos(theta_s) / pi)] + L_path,
// with eps the class's band emissivity (water: 1 - R(theta) of its Fresnel reflectance at the
// band centre and the viewing angle; sea foam: the sea's nadir emissivity kept to larger angles,
// radiometry/sea_foam.hpp, reflecting the hemispherical sky), L_sky = eps_sky B(T_air) the downwelling sky, E_sun the
// sun's in-band irradiance (5772 K blackbody at 1 au; clutter in the MWIR by day), and tau,
// L_path = (1 - tau) B(T_air) Beer-Lambert along the slant path (extinction falling off with a
// 1.2 km scale height) or, with a table (radiometry/atmosphere.hpp), the table's tau and L_path
// (the sun's transmission down to sea level from the same model, once per switch). Terrain without a class radiates as bare soil. Where the land cover is
// splatted (lcc/surface_blend.hpp), a pixel radiates the weighted sum of its two classes, each
// at T + temperature_contrast_k v for its region variation v, B(T + c v) interpolated by the
// quartic through the band radiance at v = 0, +-1/2, +-1, computed once per switch (within
// 1.1e-9 relative of the band integral for the table's contrasts, tests/lcc/infrared_test.cpp).
// A pixel with its own temperature (boats' parts, vessel/appearance.hpp) radiates its class's
// emissivity times the band integral at that temperature, evaluated there. Plain C++.

#include "geo/sensor_pose.hpp"
#include "lcc/infrared_config.hpp"
#include "lcc/material_table.hpp"
#include "lcc/surface_blend.hpp"
#include "radiometry/atmosphere.hpp"
#include "radiometry/band.hpp"
#include "radiometry/fresnel.hpp"
#include "radiometry/sky_map.hpp"

#include <glm/vec3.hpp>

#include <memory>
#include <optional>

#include <array>
#include <span>
#include <vector>

namespace littoral::lcc {

struct InfraredConditions {
  double air_temperature_k = 288.15;
  double sky_emissivity = 0.75;
  double extinction_per_km = 0.15;
  double scale_height_m = 1200.0;
  glm::dvec3 sun_direction_enu{0.0, 0.0, 1.0};
  // A table of the band's transmission and path radiance (a MODTRAN run) instead of Beer-Lambert.
  std::optional<radiometry::AtmosphereTable> table;
  // The band's sky radiance by direction: a user's map (user_sky: its cosine-weighted mean is
  // the sky land reflects), or the procedural clear sky of radiometry/sky_map.hpp with
  // sky_emissivity as that mean (infrared_conditions() builds it; none: the band builds it).
  std::shared_ptr<const radiometry::SkyMap> sky;
  bool user_sky = false;
};

// The conditions a scene's [infrared] table sets for `band`, with the sun's unit direction
// (its atmosphere table for the band, if any, read here: DataError naming the file if bad).
InfraredConditions infrared_conditions(const InfraredConfig& config, radiometry::BandKind band,
                                       const glm::dvec3& sun_direction_enu);

class InfraredBand {
 public:
  // The mode switch: per-class radiances for `band` (MWIR or LWIR).
  InfraredBand(const MaterialTable& table, const radiometry::SpectralBand& band,
               const InfraredConditions& conditions);

  const radiometry::SpectralBand& band() const { return band_; }
  // The downwelling sky a Lambertian surface reflects (the map's cosine-weighted mean), and the
  // sky's radiance in one direction (what the sensor sees of it, what water reflects).
  double sky_radiance() const { return sky_; }
  double sky_radiance(const glm::dvec3& direction) const { return sky_map_->at(direction); }
  double sun_irradiance() const { return sun_; }
  // Emitted in-band radiance eps B(T) of a class (package code; 255 or unknown: bare soil).
  double emitted(int class_code) const;

  // Radiance leaving the surface towards the sensor: cos_view = n . (to sensor), cos_sun = n . s;
  // `variation`: the class's region variation in [-1, 1] at the point (0: the class's mean).
  // `water_sky`: the sky radiance water reflects specularly (default: sky_radiance()).
  double surface_radiance(int class_code, double cos_view, double cos_sun,
                          double variation = 0.0, std::optional<double> water_sky = {}) const;
  double surface_radiance(const SurfaceBlend& blend, double cos_view, double cos_sun,
                          std::optional<double> water_sky = {}) const;
  // What a veil of puffs in front of the surface adds at the sensor (render/puff_pass.hpp): its
  // premultiplied source radiance through the path to its range, plus the path radiance in front
  // of the part it covers.
  double veil_radiance(double source, double coverage, double range_m, const glm::dvec3& direction,
                       double sensor_altitude_m) const;
  // Radiance at the sensor from a surface at `range_m` along `direction` (NaN range: the sky).
  double sensor_radiance(const SurfaceBlend& blend, double range_m, const glm::dvec3& direction,
                         const glm::dvec3& normal, double sensor_altitude_m) const;

 private:
  struct ClassRadiance {
    double emitted = 0.0;     // eps B(T)
    double emissivity = 0.0;
    double planck = 0.0;      // B(T)
    std::array<double, 5> varied_planck{};  // B(T + c v) at v = -1, -1/2, 0, 1/2, 1
    double temperature_contrast_k = 0.0;
    bool water = false;
    bool foam = false;  // sea foam: its emissivity by angle
  };
  const ClassRadiance& of(int class_code) const;

  radiometry::SpectralBand band_;
  InfraredConditions conditions_;
  std::vector<ClassRadiance> classes_;  // by class code
  ClassRadiance default_;
  radiometry::FresnelTable water_;
  double air_radiance_ = 0.0;  // B_band(T_air)
  radiometry::SlantPath path_;
  std::shared_ptr<const radiometry::SkyMap> sky_map_;
  double sky_ = 0.0, sun_ = 0.0;
  double sun_at_ground_ = 0.0;  // sun_ through the column down to altitude 0, once per switch
};

// One band's image from a G-buffer at the sensor's resolution (rows from the top): range
// (NaN: sky), surface (normal ENU, class code), blend (empty: one class a pixel) and each pixel's
// unit ray direction (ENU).
std::vector<float> infrared_image(const InfraredBand& band, std::span<const float> range_m,
                                  std::span<const float> surface, std::span<const float> blend,
                                  std::span<const glm::dvec3> directions, double sensor_altitude_m);

// The puffs' veil over a band's image, in place: L = (1 - A) L + veil_radiance(S, A, R_v) per pixel,
// with A the veil's coverage (channel 3), S its premultiplied source in `channel` (0: MWIR,
// 1: LWIR) and R_v its range (rows from the top, as the image).
void add_veil(const InfraredBand& band, int channel, std::span<float> image, std::span<const float> veil,
              std::span<const float> veil_range_m, const geo::PinholeIntrinsics& intrinsics,
              const geo::SensorPose& pose);

// The same for a sensor's frame: each pixel's ray from the sensor's intrinsics and pose
// (geo/sensor_pose.hpp, through the pixel's centre), the pose's altitude.
std::vector<float> infrared_frame(const InfraredBand& band, std::span<const float> range_m,
                                  std::span<const float> surface, std::span<const float> blend,
                                  const geo::PinholeIntrinsics& intrinsics, const geo::SensorPose& pose);

}  // namespace littoral::lcc
