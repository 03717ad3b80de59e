#pragma once
// The irradiance a sky map gives a surface, by the surface's normal (docs/design.md, "Flash
// ladar: passive background"): E(n) = integral over the upper hemisphere of L(w) max(0, n . w) dw,
// what a Lambertian surface of reflectance rho turns into the radiance rho E(n) / pi. Ground
// below the horizon is not a source here (the surface's own scene reflects it, not the sky).
// The quadrature runs over the map's texels with their exact solid angles and is normalised by
// the closed form of the same integral for a uniform sky, pi (1 + n_z) / 2 (the sky view factor
// of a tilted plane), so a uniform sky gives pi L (1 + n_z) / 2 exactly whatever the map's size.
// Precomputed once per sky as a small cube map over normals, looked up bilinearly per sample.
// Plain C++.

#include "radiometry/sky_map.hpp"

#include <glm/vec3.hpp>

namespace littoral::radiometry {

// E(n) for unit `normal`, by quadrature over every texel of `sky` above the horizon.
double sky_irradiance(const SkyMap& sky, const glm::dvec3& normal, int channel = 0);

// E(n) precomputed on a `size` x `size` cube map over normals. The map holds E(n) over its
// uniform-sky value pi (1 + n_z) / 2 (the visible sky's cosine-weighted mean radiance), which
// varies slowly with n; a lookup interpolates it bilinearly and multiplies the factor back, so a
// uniform sky is exact at every normal and the error of a real sky falls with the size
// (docs/bench/sky_irradiance.csv).
class SkyIrradiance {
 public:
  SkyIrradiance(const SkyMap& sky, int size, int channel = 0);
  double at(const glm::dvec3& normal) const;
  int size() const { return mean_.size(); }

 private:
  SkyMap mean_;
};

}  // namespace littoral::radiometry
