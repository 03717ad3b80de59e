#pragma once
// Fresnel reflectance of a smooth interface from air (n = 1) into a medium of complex refractive
// index m = n + i kappa (Born & Wolf, Principles of Optics, sec. 1.5 and 14.2), unpolarised, and
// the emissivity 1 - R of an opaque medium by Kirchhoff's law; water's index per wavelength from
// representative values of Hale & Querry (1973, Appl. Opt. 12, 555); and a table of R over the
// cosine of incidence, built once per band, for the passes to interpolate. Plain C++.

#include <complex>
#include <vector>

namespace littoral::radiometry {

struct Reflectance {
  double s = 0.0;  // perpendicular (TE) polarisation
  double p = 0.0;  // parallel (TM)
  double unpolarised() const { return 0.5 * (s + p); }
};

// cos_incidence in [0, 1] (1 = normal incidence).
Reflectance fresnel_reflectance(double cos_incidence, std::complex<double> index);

// Water at 25 C (Hale & Querry 1973, values at 0.55, 1.064, 1.55, 4 and 10 um, interpolated
// linearly in wavelength between them and held beyond): n + i kappa.
std::complex<double> water_refractive_index(double wavelength_m);

class FresnelTable {
 public:
  // `samples` values of R, uniform in cos(incidence) over [0, 1].
  FresnelTable(std::complex<double> index, int samples = 1025);
  double reflectance(double cos_incidence) const;            // unpolarised, interpolated
  double emissivity(double cos_incidence) const { return 1.0 - reflectance(cos_incidence); }
  const std::vector<float>& values() const { return values_; }  // for a GPU lookup texture

 private:
  std::vector<float> values_;
};

}  // namespace littoral::radiometry
