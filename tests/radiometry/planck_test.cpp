// Planck band radiance against adaptive quadrature of Planck's law and its closed forms
// (Stefan-Boltzmann, Wien), from 1 K to 6000 K.

#include "core/quadrature.hpp"
#include "radiometry/band.hpp"
#include "radiometry/planck.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace littoral::radiometry {
namespace {

// Quadrature of L_lambda over [lo, hi] in log wavelength, to a relative 1e-10.
double quadrature(double lo, double hi, double t) {
  auto f = [&](double u) {
    const double l = std::exp(u);
    return spectral_radiance(l, t) * l;
  };
  // A rough value (composite Simpson, 2000 intervals) sets the absolute tolerance.
  const double a = std::log(lo), b = std::log(hi), step = (b - a) / 2000.0;
  double rough = f(a) + f(b);
  for (int i = 1; i < 2000; ++i) rough += (i % 2 ? 4.0 : 2.0) * f(a + i * step);
  rough *= step / 3.0;
  if (!(rough > 1e-300)) return rough;
  return adaptive_simpson(f, a, b, 1e-11 * rough);
}

TEST(PlanckTest, BandRadianceMatchesQuadratureToOnePartInAMillion) {
  const SpectralBand bands[] = {visual_band(), mwir_band(), lwir_band(), laser_band(1.064e-6),
                                laser_band(1.55e-6, 10e-9)};
  for (const SpectralBand& band : bands) {
    for (double t : {1.0, 10.0, 50.0, 100.0, 200.0, 288.15, 300.0, 500.0, 1000.0, 3000.0, 5778.0,
                     6000.0}) {
      const double exact = band_radiance(band.lo_m, band.hi_m, t);
      ASSERT_TRUE(std::isfinite(exact) && exact >= 0.0) << band.name() << " at " << t << " K";
      const double reference = quadrature(band.lo_m, band.hi_m, t);
      if (reference < 1e-280) {
        EXPECT_LT(exact, 1e-270) << band.name() << " at " << t << " K";  // underflows to ~0
        continue;
      }
      EXPECT_NEAR(exact, reference, 1e-6 * reference) << band.name() << " at " << t << " K";
    }
  }
}

TEST(PlanckTest, WholeSpectrumIsStefanBoltzmannOverPi) {
  for (double t : {1.0, 77.0, 300.0, 6000.0, 1e5}) {
    const double total = band_radiance(1e-12, std::numeric_limits<double>::infinity(), t);
    const double expected = kStefanBoltzmann * std::pow(t, 4) / std::numbers::pi;
    EXPECT_NEAR(total, expected, 1e-8 * expected) << t;
  }
}

TEST(PlanckTest, SpectralPeakFollowsWien) {
  const double t = 300.0, wien = 2.897771955e-3 / t;
  double best = 0.0, argmax = 0.0;
  for (double l = 5e-6; l < 15e-6; l += 1e-10) {
    const double v = spectral_radiance(l, t);
    if (v > best) best = v, argmax = l;
  }
  EXPECT_NEAR(argmax, wien, 2e-10);
}

TEST(PlanckTest, ExtremesStayFinite) {
  for (double t : {0.0, 1e-3, 1.0, 6000.0, 1e6}) {
    for (double l : {1e-9, 0.5e-6, 10e-6, 1e-2}) {
      const double v = spectral_radiance(l, t);
      EXPECT_TRUE(std::isfinite(v) && v >= 0.0) << l << " m at " << t << " K";
    }
    const double b = band_radiance(8e-6, 12e-6, t);
    EXPECT_TRUE(std::isfinite(b) && b >= 0.0) << t;
  }
  EXPECT_EQ(band_radiance(3e-6, 5e-6, 1.0), 0.0);  // e^-3600: below the smallest double
}

TEST(PlanckTest, BrightnessTemperatureInvertsTheBandRadiance) {
  for (const SpectralBand& band : {mwir_band(), lwir_band()}) {
    for (double t : {150.0, 250.0, 288.15, 320.0, 1200.0, 6000.0}) {
      EXPECT_NEAR(brightness_temperature(band.lo_m, band.hi_m, band_radiance(band.lo_m, band.hi_m, t)),
                  t, 1e-8 * t) << band.name();
    }
  }
}

}  // namespace
}  // namespace littoral::radiometry
