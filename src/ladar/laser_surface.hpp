#pragma once
// Reflection at the laser line (docs/design.md, "Flash ladar: reflection"): per material class a
// normalised Blinn-Phong BRDF with the class's in-band diffuse reflectance rho_d, specular
// coefficient k_s and exponent s (lcc/material_table.hpp),
//   f(l, v) = rho_d / pi + k_s F (s + 8) / (8 pi) (n . h)^s,   h = (l + v) / |l + v|,
// where F = 1 for land and, for water, the Fresnel reflectance of water at the line for the
// microfacet incidence l . h (radiometry/fresnel.hpp): specular water returns the pulse only
// near normal incidence. The monostatic case (l = v) gives n . h = cos(incidence), l . h = 1.
// Terrain without a class is Lambertian with a default reflectance. A splatted pixel
// (lcc/surface_blend.hpp) reflects the weighted sum of its two classes' BRDFs, each class's
// diffuse reflectance scaled by 1 + texture_contrast v for its region variation v. Plain C++.

#include "lcc/material_table.hpp"
#include "lcc/surface_blend.hpp"
#include "radiometry/fresnel.hpp"

#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

namespace littoral::ladar {

struct LaserMaterial {
  double diffuse = 0.0;    // rho_d in [0, 1]
  double specular = 0.0;   // k_s
  double shininess = 1.0;  // s
  bool water = false;      // specular lobe weighted by the Fresnel reflectance of water
  double contrast = 0.0;   // relative diffuse variation across the class's region
};

class LaserSurfaces {
 public:
  LaserSurfaces(const lcc::MaterialTable& table, double wavelength_m, double default_reflectance);

  // Class code as the package stores it (lcc::Material; 255 or unknown: the default).
  const LaserMaterial& material(int class_code) const;

  // f (1/sr) for unit normal n, unit direction to the light l and to the viewer v.
  double brdf(int class_code, const glm::dvec3& n, const glm::dvec3& l, const glm::dvec3& v) const;
  double brdf(const lcc::SurfaceBlend& blend, const glm::dvec3& n, const glm::dvec3& l,
              const glm::dvec3& v) const;
  // The monostatic BRDF (light at the viewer) for cos(incidence) = n . v.
  double monostatic_brdf(int class_code, double cos_incidence) const;
  double monostatic_brdf(const lcc::SurfaceBlend& blend, double cos_incidence) const;

  // The class's material with its diffuse reflectance at region variation v.
  LaserMaterial varied(int class_code, double variation) const;
  // The weight of the specular lobe's reflection for cos(incidence) on the microfacet: water's
  // Fresnel reflectance at the line, 1 for land.
  double specular_fresnel(const LaserMaterial& m, double cos_incidence) const;

 private:
  double lobe(const LaserMaterial& m, double cos_half, double cos_light_half) const;
  double half_vector_lobe(const LaserMaterial& m, const glm::dvec3& n, const glm::dvec3& l,
                          const glm::dvec3& v) const;
  std::vector<LaserMaterial> by_code_;  // index: class code
  LaserMaterial default_;
  radiometry::FresnelTable water_;
};

}  // namespace littoral::ladar
