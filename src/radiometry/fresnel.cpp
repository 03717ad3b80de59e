#include "radiometry/fresnel.hpp"

#include "core/check.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace littoral::radiometry {

Reflectance fresnel_reflectance(double cos_incidence, std::complex<double> index) {
  LITTORAL_CHECK(cos_incidence >= 0.0 && cos_incidence <= 1.0, "cos(incidence) in [0, 1]");
  const double ci = cos_incidence;
  const double si2 = 1.0 - ci * ci;
  // Snell with a complex index: cos(theta_t) = sqrt(1 - sin^2(theta_i) / m^2), the root with a
  // non-negative real part.
  const std::complex<double> ct = std::sqrt(1.0 - si2 / (index * index));
  const std::complex<double> rs = (ci - index * ct) / (ci + index * ct);
  const std::complex<double> rp = (index * ci - ct) / (index * ci + ct);
  return {std::norm(rs), std::norm(rp)};
}

std::complex<double> water_refractive_index(double wavelength_m) {
  struct Point {
    double wavelength_m, n, kappa;
  };
  static constexpr std::array<Point, 5> kWater = {{{0.55e-6, 1.333, 2.0e-9},
                                                   {1.064e-6, 1.326, 4.0e-6},
                                                   {1.55e-6, 1.318, 1.0e-4},
                                                   {4.0e-6, 1.351, 4.6e-3},
                                                   {10.0e-6, 1.218, 5.08e-2}}};
  LITTORAL_CHECK(wavelength_m > 0.0, "wavelength > 0");
  if (wavelength_m <= kWater.front().wavelength_m) return {kWater.front().n, kWater.front().kappa};
  if (wavelength_m >= kWater.back().wavelength_m) return {kWater.back().n, kWater.back().kappa};
  std::size_t i = 1;
  while (kWater[i].wavelength_m < wavelength_m) ++i;
  const Point& a = kWater[i - 1];
  const Point& b = kWater[i];
  const double f = (wavelength_m - a.wavelength_m) / (b.wavelength_m - a.wavelength_m);
  return {a.n + f * (b.n - a.n), a.kappa + f * (b.kappa - a.kappa)};
}

FresnelTable::FresnelTable(std::complex<double> index, int samples) {
  LITTORAL_CHECK(samples >= 2, "at least two samples");
  values_.resize(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i) {
    const double c = static_cast<double>(i) / (samples - 1);
    values_[static_cast<std::size_t>(i)] =
        static_cast<float>(fresnel_reflectance(c, index).unpolarised());
  }
}

double FresnelTable::reflectance(double cos_incidence) const {
  const double u = std::clamp(cos_incidence, 0.0, 1.0) * static_cast<double>(values_.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(u), values_.size() - 2);
  const double f = u - static_cast<double>(i);
  return values_[i] + f * (values_[i + 1] - values_[i]);
}

}  // namespace littoral::radiometry
