#include "lcc/infrared.hpp"

#include "core/check.hpp"
#include "core/parallel.hpp"
#include "radiometry/planck.hpp"
#include "radiometry/sea_foam.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace littoral::lcc {
namespace {

constexpr double kSunTemperatureK = 5772.0;
constexpr int kSkyFace = 32;  // texels a side of the procedural sky's faces
constexpr double kSunAngularRadius = 6.957e8 / 1.495978707e11;

// The band's procedural clear sky (radiometry/sky_map.hpp).
std::shared_ptr<const radiometry::SkyMap> procedural_sky(const radiometry::SpectralBand& band,
                                                         double air_temperature_k, double emissivity) {
  return std::make_shared<const radiometry::SkyMap>(radiometry::procedural_infrared_sky(
      radiometry::band_radiance(band.lo_m, band.hi_m, air_temperature_k), emissivity, kSkyFace));
}

}  // namespace

InfraredConditions infrared_conditions(const InfraredConfig& ir, radiometry::BandKind band,
                                       const glm::dvec3& sun_direction_enu) {
  InfraredConditions c;
  c.air_temperature_k = ir.air_temperature_k;
  const bool mwir = band == radiometry::BandKind::kMwir;
  c.sky_emissivity = mwir ? ir.sky_emissivity_mwir : ir.sky_emissivity_lwir;
  c.extinction_per_km = mwir ? ir.extinction_mwir_per_km : ir.extinction_lwir_per_km;
  c.sun_direction_enu = sun_direction_enu;
  const std::optional<std::string>& table = mwir ? ir.atmosphere_table_mwir : ir.atmosphere_table_lwir;
  if (table) c.table = radiometry::AtmosphereTable::read_csv(*table);
  const std::optional<std::string>& sky = mwir ? ir.sky_map_mwir : ir.sky_map_lwir;
  if (sky) {
    c.sky = std::make_shared<const radiometry::SkyMap>(radiometry::SkyMap::from_lat_long(*sky, 64, 1));
    c.user_sky = true;
  } else {  // built here, once per renderer, not at every band switch
    c.sky = procedural_sky(mwir ? radiometry::mwir_band() : radiometry::lwir_band(),
                           c.air_temperature_k, c.sky_emissivity);
  }
  return c;
}

InfraredBand::InfraredBand(const MaterialTable& table, const radiometry::SpectralBand& band,
                           const InfraredConditions& conditions)
    : band_(band),
      conditions_(conditions),
      water_(radiometry::water_refractive_index(band.centre_m())),
      air_radiance_(radiometry::band_radiance(band.lo_m, band.hi_m, conditions.air_temperature_k)),
      path_(conditions.table ? radiometry::SlantPath(*conditions.table)
                             : radiometry::SlantPath(radiometry::BeerLambert{
                                   conditions.extinction_per_km / 1000.0,
                                   conditions.scale_height_m, air_radiance_})) {
  LITTORAL_CHECK(band.kind == radiometry::BandKind::kMwir || band.kind == radiometry::BandKind::kLwir,
                 "an infrared band");
  const double sun_elevation =
      std::asin(std::clamp(conditions.sun_direction_enu.z, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  const BandAttributes attributes = band_attributes(table, band, sun_elevation);
  for (std::size_t i = 0; i < table.all().size(); ++i) {
    const MaterialProperties& m = table.all()[i];
    const auto code = static_cast<std::size_t>(m.material);
    if (classes_.size() <= code) classes_.resize(code + 1);
    const bool water = is_water(m.material);
    const double emissivity = 1.0 - attributes.reflectance[i];
    const double planck = emissivity > 0.0 ? attributes.emitted_radiance[i] / emissivity : 0.0;
    ClassRadiance& c = classes_[code];
    c = {attributes.emitted_radiance[i], emissivity, planck, {}, m.temperature_contrast_k, water,
         m.material == Material::kSeaFoam};
    // B at T + temperature_contrast_k v for the five nodes v = -1, -1/2, 0, 1/2, 1.
    const double t = m.temperature(sun_elevation);
    for (std::size_t k = 0; k < c.varied_planck.size(); ++k) {
      const double v = -1.0 + 0.5 * static_cast<double>(k);
      c.varied_planck[k] = k == 2 ? planck
                                  : radiometry::band_radiance(band.lo_m, band.hi_m,
                                                              t + m.temperature_contrast_k * v);
    }
    if (m.material == Material::kBareSoil) default_ = classes_[code];
  }
  sky_map_ = conditions.sky ? conditions.sky
                            : procedural_sky(band, conditions.air_temperature_k, conditions.sky_emissivity);
  sky_ = conditions.user_sky ? sky_map_->hemispherical_mean() : conditions.sky_emissivity * air_radiance_;
  sun_ = std::numbers::pi * radiometry::band_radiance(band.lo_m, band.hi_m, kSunTemperatureK) *
         kSunAngularRadius * kSunAngularRadius;
  const double elevation = std::asin(std::clamp(conditions.sun_direction_enu.z, -1.0, 1.0));
  sun_at_ground_ = sun_ * path_.sun_transmission(0.0, elevation);
}

const InfraredBand::ClassRadiance& InfraredBand::of(int class_code) const {
  if (class_code < 0 || static_cast<std::size_t>(class_code) >= classes_.size()) return default_;
  const ClassRadiance& c = classes_[static_cast<std::size_t>(class_code)];
  return c.emissivity > 0.0 ? c : default_;
}

double InfraredBand::emitted(int class_code) const { return of(class_code).emitted; }

double InfraredBand::surface_radiance(int class_code, double cos_view, double cos_sun,
                                      double variation, std::optional<double> water_sky) const {
  const ClassRadiance& c = of(class_code);
  double emissivity = c.emissivity, emitted = c.emitted;
  if (c.water) {  // Kirchhoff with the Fresnel reflectance at the viewing angle
    emissivity = water_.emissivity(std::clamp(cos_view, 0.0, 1.0));
    emitted = emissivity * c.planck;
  } else if (c.foam) {  // the sea's emissivity kept to larger angles (radiometry/sea_foam.hpp)
    emissivity = radiometry::foam_emissivity(c.emissivity, water_, cos_view);
    emitted = emissivity * c.planck;
  } else if (variation != 0.0 && c.temperature_contrast_k > 0.0) {  // B(T + c v)
    emitted = emissivity * radiometry::quartic_through_nodes(c.varied_planck, std::clamp(variation, -1.0, 1.0));
  }
  double reflected = c.water && water_sky ? *water_sky : sky_;
  if (cos_sun > 0.0) reflected += sun_at_ground_ * cos_sun / std::numbers::pi;
  return emitted + (1.0 - emissivity) * reflected;
}

double InfraredBand::surface_radiance(const SurfaceBlend& blend, double cos_view, double cos_sun,
                                      std::optional<double> water_sky) const {
  if (blend.temperature_k > 0.0) {  // a surface at its own temperature: eps B(T) exactly
    const ClassRadiance& c = of(blend.primary);
    double reflected = sky_;
    if (cos_sun > 0.0) reflected += sun_at_ground_ * cos_sun / std::numbers::pi;
    return c.emissivity * radiometry::band_radiance(band_.lo_m, band_.hi_m, blend.temperature_k) +
           (1.0 - c.emissivity) * reflected;
  }
  const double first = surface_radiance(blend.primary, cos_view, cos_sun, blend.variation, water_sky);
  if (blend.weight <= 0.0) return first;
  return (1.0 - blend.weight) * first +
         blend.weight * surface_radiance(blend.second, cos_view, cos_sun, blend.second_variation, water_sky);
}

double InfraredBand::sensor_radiance(const SurfaceBlend& blend, double range_m,
                                     const glm::dvec3& direction, const glm::dvec3& normal,
                                     double sensor_altitude_m) const {
  if (std::isnan(range_m)) return sky_map_->at(direction);  // the sky seen directly
  const double target_altitude = sensor_altitude_m + range_m * direction.z;
  const radiometry::PathOptics path = path_.path(sensor_altitude_m, target_altitude, range_m);
  const double cos_view = -glm::dot(normal, direction);
  const double cos_sun = glm::dot(normal, conditions_.sun_direction_enu);
  // Water mirrors the sky (rays that would meet the sea again see the low sky, as in the visual);
  // land reflects the hemispherical mean, so the map is looked up for water only.
  std::optional<double> water_sky;
  if (of(blend.primary).water || (blend.weight > 0.0 && of(blend.second).water)) {
    glm::dvec3 mirror = direction + 2.0 * cos_view * normal;
    mirror.z = std::abs(mirror.z);
    water_sky = sky_map_->at(mirror);
  }
  return path.transmission * surface_radiance(blend, cos_view, cos_sun, water_sky) + path.path_radiance;
}

double InfraredBand::veil_radiance(double source, double coverage, double range_m, const glm::dvec3& direction,
                                   double sensor_altitude_m) const {
  if (!(coverage > 0.0) || std::isnan(range_m)) return 0.0;
  const radiometry::PathOptics path =
      path_.path(sensor_altitude_m, sensor_altitude_m + range_m * direction.z, range_m);
  return path.transmission * source + coverage * path.path_radiance;
}

void add_veil(const InfraredBand& band, int channel, std::span<float> image, std::span<const float> veil,
              std::span<const float> veil_range_m, const geo::PinholeIntrinsics& intrinsics,
              const geo::SensorPose& pose) {
  LITTORAL_CHECK(veil.size() == 4 * image.size() && veil_range_m.size() == image.size() && channel >= 0 && channel < 2,
                 "a veil for every pixel");
  const geo::PixelRays pixel_ray(intrinsics, pose);
  const int width = intrinsics.width_px;
  for (std::size_t p = 0; p < image.size(); ++p) {
    const double coverage = veil[4 * p + 3];
    if (!(coverage > 0.0)) continue;
    const glm::dvec3 ray = pixel_ray(glm::dvec2(static_cast<double>(p % static_cast<std::size_t>(width)) + 0.5,
                                                static_cast<double>(p / static_cast<std::size_t>(width)) + 0.5));
    image[p] = static_cast<float>((1.0 - coverage) * image[p] +
                                  band.veil_radiance(veil[4 * p + static_cast<std::size_t>(channel)], coverage,
                                                     veil_range_m[p], ray, pose.geodetic.height_m));
  }
}

std::vector<float> infrared_image(const InfraredBand& band, std::span<const float> range_m,
                                  std::span<const float> surface, std::span<const float> blend,
                                  std::span<const glm::dvec3> directions, double sensor_altitude_m) {
  LITTORAL_CHECK(surface.size() == 4 * range_m.size() && directions.size() == range_m.size() &&
                     (blend.empty() || blend.size() == surface.size()),
                 "a G-buffer and a ray per pixel");
  std::vector<float> image(range_m.size());
  parallel_for(range_m.size(), [&](std::size_t p) {
    const glm::dvec3 normal(surface[4 * p], surface[4 * p + 1], surface[4 * p + 2]);
    image[p] = static_cast<float>(band.sensor_radiance(surface_blend(surface, blend, p), range_m[p],
                                                       directions[p], normal, sensor_altitude_m));
  });
  return image;
}

std::vector<float> infrared_frame(const InfraredBand& band, std::span<const float> range_m,
                                  std::span<const float> surface, std::span<const float> blend,
                                  const geo::PinholeIntrinsics& intrinsics, const geo::SensorPose& pose) {
  const int width = intrinsics.width_px, height = intrinsics.height_px;
  std::vector<glm::dvec3> rays(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  const geo::PixelRays pixel_ray(intrinsics, pose);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      rays[static_cast<std::size_t>(y) * width + x] = pixel_ray(glm::dvec2(x + 0.5, y + 0.5));
    }
  }
  return infrared_image(band, range_m, surface, blend, rays, pose.geodetic.height_m);
}

}  // namespace littoral::lcc
