#include "ladar/passive_background.hpp"

#include "core/check.hpp"
#include "radiometry/planck.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace littoral::ladar {
namespace {

constexpr int kSkyFace = 32;  // texels a side of the procedural sky's faces

}  // namespace

PassiveBackground::PassiveBackground(const lcc::MaterialTable& table, double lo_m, double hi_m,
                                     const BackgroundConditions& conditions)
    : lo_m_(lo_m),
      hi_m_(hi_m),
      air_radiance_(band_radiance(conditions.air_temperature_k)),
      diffuse_ratio_(conditions.sky ? 0.0 : conditions.sky_diffuse_ratio),
      sky_(conditions.sky ? conditions.sky
                          : std::make_shared<const radiometry::SkyMap>(radiometry::procedural_infrared_sky(
                                air_radiance_, conditions.sky_emissivity, kSkyFace))),
      irradiance_(*sky_, conditions.irradiance_size) {
  LITTORAL_CHECK(lo_m > 0.0 && hi_m > lo_m && conditions.sky_diffuse_ratio >= 0.0,
                 "a filter band and a diffuse ratio >= 0");
  const double sun_elevation_deg =
      std::asin(std::clamp(conditions.sun_direction_enu.z, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  for (const lcc::MaterialProperties& row : table.all()) {
    const auto code = static_cast<std::size_t>(row.material);
    if (classes_.size() <= code) classes_.resize(code + 1);
    ClassEmission& c = classes_[code];
    const double t = row.temperature(sun_elevation_deg);
    c.contrast_k = row.temperature_contrast_k;
    c.present = true;
    for (std::size_t k = 0; k < c.planck.size(); ++k) {
      c.planck[k] = band_radiance(t + c.contrast_k * (-1.0 + 0.5 * static_cast<double>(k)));
    }
    if (row.material == lcc::Material::kBareSoil) default_ = c;
  }
}

double PassiveBackground::band_radiance(double temperature_k) const {
  return radiometry::band_radiance(lo_m_, hi_m_, temperature_k);
}

double PassiveBackground::emitted(int class_code, double variation, double temperature_k,
                                  double emissivity) const {
  if (temperature_k > 0.0) return emissivity * band_radiance(temperature_k);
  const bool known = class_code >= 0 && static_cast<std::size_t>(class_code) < classes_.size() &&
                     classes_[static_cast<std::size_t>(class_code)].present;
  const ClassEmission& c = known ? classes_[static_cast<std::size_t>(class_code)] : default_;
  const double planck = variation != 0.0 && c.contrast_k > 0.0
                            ? radiometry::quartic_through_nodes(c.planck, std::clamp(variation, -1.0, 1.0))
                            : c.planck[2];
  return emissivity * planck;
}

void PassiveBackground::add_surface(const LaserSurfaces& surfaces, const lcc::SurfaceBlend& blend,
                                    const glm::dvec3& normal, const glm::dvec3& direction,
                                    double daylight, PassiveTerms& out) const {
  const double cos_view = -glm::dot(normal, direction);
  if (cos_view <= 0.0) return;  // the back of a surface sends the sensor nothing
  glm::dvec3 mirror = direction + 2.0 * cos_view * normal;
  mirror.z = std::abs(mirror.z);
  const double mirror_sky = sky_radiance(mirror, daylight);
  const double diffuse_sky = sky_irradiance(normal, daylight) / std::numbers::pi;
  const auto one = [&](int code, double variation, double temperature_k, double weight) {
    const LaserMaterial m = surfaces.varied(code, variation);
    const double specular = m.specular * surfaces.specular_fresnel(m, cos_view);
    const double emissivity = std::clamp(1.0 - m.diffuse - specular, 0.0, 1.0);  // Kirchhoff
    out.sky += weight * (m.diffuse * diffuse_sky + specular * mirror_sky);
    out.emission += weight * emitted(code, variation, temperature_k, emissivity);
  };
  one(blend.primary, blend.variation, blend.temperature_k, 1.0 - blend.weight);
  if (blend.weight > 0.0) one(blend.second, blend.second_variation, 0.0, blend.weight);
}

}  // namespace littoral::ladar
