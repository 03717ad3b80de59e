#include "radiometry/planck.hpp"

#include "core/check.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace littoral::radiometry {
namespace {

constexpr double kPi4Over15 = std::numbers::pi * std::numbers::pi * std::numbers::pi *
                              std::numbers::pi / 15.0;

// Integral of x^3 / (e^x - 1) from x to infinity (Widger & Woodall), for x >= 2.
double tail_series(double x) {
  double sum = 0.0;
  for (int k = 1; k <= 60; ++k) {
    const double kk = k;
    const double term = std::exp(-kk * x) *
                        (x * x * x / kk + 3.0 * x * x / (kk * kk) + 6.0 * x / (kk * kk * kk) +
                         6.0 / (kk * kk * kk * kk));
    sum += term;
    if (term <= 1e-17 * sum) break;
  }
  return sum;
}

// Integral of x^3 / (e^x - 1) from 0 to x, for x < 2: x^3 / (e^x - 1) = sum B_n x^(n+2) / n!,
// integrated term by term (B_n the Bernoulli numbers; the series converges for x < 2 pi).
double head_series(double x) {
  // B_n / n! for n = 0, 1, 2, 4, ... 22 (odd n > 1 vanish).
  constexpr double kCoefficients[] = {
      1.0, -0.5, 1.0 / 12.0, -1.0 / 720.0, 1.0 / 30240.0, -1.0 / 1209600.0,
      1.0 / 47900160.0, -691.0 / 1307674368000.0, 1.0 / 74724249600.0,
      -3617.0 / 10670622842880000.0, 43867.0 / 5109094217170944000.0,
      -174611.0 / 802857662698291200000.0, 77683.0 / 14101100039391805440000.0};
  constexpr int kPowers[] = {0, 1, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22};
  double sum = 0.0;
  for (std::size_t i = 0; i < std::size(kCoefficients); ++i) {
    const int p = kPowers[i] + 3;  // integral of x^(n+2) is x^(n+3) / (n+3)
    sum += kCoefficients[i] * std::pow(x, p) / p;
  }
  return sum;
}

// Integral of x^3 / (e^x - 1) from x to infinity, for any x >= 0.
double upper_integral(double x) {
  if (x >= 2.0) return tail_series(x);
  return kPi4Over15 - head_series(x);
}

}  // namespace

double spectral_radiance(double wavelength_m, double temperature_k) {
  LITTORAL_CHECK(wavelength_m > 0.0 && temperature_k >= 0.0, "wavelength > 0, temperature >= 0");
  if (temperature_k == 0.0) return 0.0;
  const double x = kC2 / (wavelength_m * temperature_k);
  const double l5 = std::pow(wavelength_m, 5);
  // e^-x / (1 - e^-x) rather than 1 / (e^x - 1): no overflow for large x.
  const double e = std::exp(-x);
  return kC1L / l5 * (x < 1e-3 ? 1.0 / std::expm1(x) : e / (1.0 - e));
}

double band_radiance(double lo_m, double hi_m, double temperature_k) {
  LITTORAL_CHECK(lo_m > 0.0 && hi_m > lo_m, "0 < lo < hi");
  LITTORAL_CHECK(temperature_k >= 0.0, "temperature >= 0");
  if (temperature_k == 0.0) return 0.0;
  // With x = c2 / (lambda T): integral of L_lambda d lambda = c1L T^4 / c2^4 * integral of
  // x^3 / (e^x - 1) dx between x(hi) and x(lo).
  const double x_lo = kC2 / (hi_m * temperature_k);
  const double x_hi = kC2 / (lo_m * temperature_k);
  const double scale = kC1L * std::pow(temperature_k / kC2, 4);
  // Both ends in the tail: subtract tails (each small and exact); else head differences.
  double integral;
  if (x_lo >= 2.0) {
    integral = tail_series(x_lo) - tail_series(x_hi);
  } else if (x_hi < 2.0) {
    integral = head_series(x_hi) - head_series(x_lo);
  } else {
    integral = upper_integral(x_lo) - tail_series(x_hi);
  }
  return scale * std::max(0.0, integral);
}

double brightness_temperature(double lo_m, double hi_m, double radiance) {
  LITTORAL_CHECK(radiance > 0.0 && std::isfinite(radiance), "radiance > 0 and finite");
  // Start from the temperature of the band centre's spectral radiance over the band width.
  const double centre = std::isfinite(hi_m) ? 0.5 * (lo_m + hi_m) : 2.0 * lo_m;
  const double width = std::isfinite(hi_m) ? hi_m - lo_m : lo_m;
  const double lambda_l = radiance / width;
  double t = kC2 / (centre * std::log1p(kC1L / (std::pow(centre, 5) * lambda_l)));
  for (int i = 0; i < 60; ++i) {
    const double f = std::log(band_radiance(lo_m, hi_m, t)) - std::log(radiance);
    const double h = 1e-4 * t;
    const double df = (std::log(band_radiance(lo_m, hi_m, t + h)) -
                       std::log(band_radiance(lo_m, hi_m, t - h))) / (2.0 * h);
    const double step = f / df;
    t -= step;
    if (std::abs(step) < 1e-12 * t) break;
  }
  return t;
}

double quartic_through_nodes(const std::array<double, 5>& values, double v) {
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double vi = -1.0 + 0.5 * i;
    double term = values[static_cast<std::size_t>(i)];
    for (int j = 0; j < 5; ++j) {
      if (j != i) term *= (v - (-1.0 + 0.5 * j)) / (vi - (-1.0 + 0.5 * j));
    }
    sum += term;
  }
  return sum;
}

}  // namespace littoral::radiometry
