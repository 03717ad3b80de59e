#include "ladar/laser_surface.hpp"

#include "core/check.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace littoral::ladar {

LaserSurfaces::LaserSurfaces(const lcc::MaterialTable& table, double wavelength_m,
                             double default_reflectance)
    : water_(radiometry::water_refractive_index(wavelength_m)) {
  LITTORAL_CHECK(default_reflectance >= 0.0 && default_reflectance <= 1.0,
                 "a default reflectance in [0, 1]");
  default_.diffuse = default_reflectance;
  for (const lcc::MaterialProperties& row : table.all()) {
    const auto code = static_cast<std::size_t>(row.material);
    if (by_code_.size() <= code) by_code_.resize(code + 1, default_);
    by_code_[code] = {row.laser_reflectance(wavelength_m), row.specular, row.shininess,
                      lcc::is_water(row.material), row.texture_contrast};
  }
}

const LaserMaterial& LaserSurfaces::material(int class_code) const {
  if (class_code < 0 || static_cast<std::size_t>(class_code) >= by_code_.size()) return default_;
  return by_code_[static_cast<std::size_t>(class_code)];
}

double LaserSurfaces::lobe(const LaserMaterial& m, double cos_half, double cos_light_half) const {
  double value = m.diffuse / std::numbers::pi;
  if (m.specular > 0.0 && cos_half > 0.0) {
    const double fresnel = specular_fresnel(m, cos_light_half);
    value += m.specular * fresnel * (m.shininess + 8.0) / (8.0 * std::numbers::pi) *
             std::pow(cos_half, m.shininess);
  }
  return value;
}

double LaserSurfaces::half_vector_lobe(const LaserMaterial& m, const glm::dvec3& n,
                                       const glm::dvec3& l, const glm::dvec3& v) const {
  const glm::dvec3 sum = l + v;
  const double length = glm::length(sum);
  if (length < 1e-12) return m.diffuse / std::numbers::pi;  // grazing, opposite
  const glm::dvec3 h = sum / length;
  return lobe(m, glm::dot(n, h), glm::dot(l, h));
}

double LaserSurfaces::brdf(int class_code, const glm::dvec3& n, const glm::dvec3& l,
                           const glm::dvec3& v) const {
  return half_vector_lobe(material(class_code), n, l, v);
}

double LaserSurfaces::monostatic_brdf(int class_code, double cos_incidence) const {
  return lobe(material(class_code), cos_incidence, 1.0);
}

double LaserSurfaces::specular_fresnel(const LaserMaterial& m, double cos_incidence) const {
  return m.water ? water_.reflectance(std::clamp(cos_incidence, 0.0, 1.0)) : 1.0;
}

LaserMaterial LaserSurfaces::varied(int class_code, double variation) const {
  LaserMaterial m = material(class_code);
  m.diffuse = std::clamp(m.diffuse * (1.0 + m.contrast * variation), 0.0, 1.0);
  return m;
}

double LaserSurfaces::brdf(const lcc::SurfaceBlend& b, const glm::dvec3& n, const glm::dvec3& l,
                           const glm::dvec3& v) const {
  const double first = half_vector_lobe(varied(b.primary, b.variation), n, l, v);
  if (b.weight <= 0.0) return first;
  return (1.0 - b.weight) * first + b.weight * half_vector_lobe(varied(b.second, b.second_variation), n, l, v);
}

double LaserSurfaces::monostatic_brdf(const lcc::SurfaceBlend& b, double cos_incidence) const {
  const double first = lobe(varied(b.primary, b.variation), cos_incidence, 1.0);
  if (b.weight <= 0.0) return first;
  return (1.0 - b.weight) * first + b.weight * lobe(varied(b.second, b.second_variation), cos_incidence, 1.0);
}

}  // namespace littoral::ladar
