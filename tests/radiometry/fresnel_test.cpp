// Fresnel reflectance against the closed forms: normal incidence, Brewster's angle, grazing
// incidence, energy conservation at a dielectric, and the table against the equations.

#include "radiometry/fresnel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace littoral::radiometry {
namespace {

TEST(FresnelTest, NormalIncidenceIsTheClosedForm) {
  for (std::complex<double> m : {std::complex<double>(1.333, 0.0), {1.218, 0.0508}, {1.351, 0.0046}}) {
    const Reflectance r = fresnel_reflectance(1.0, m);
    const double n = m.real(), k = m.imag();
    const double expected = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
    EXPECT_NEAR(r.s, expected, 1e-14);
    EXPECT_NEAR(r.p, expected, 1e-14);
  }
  // Water in the visible: 2.0 % at normal incidence.
  EXPECT_NEAR(fresnel_reflectance(1.0, 1.333).unpolarised(), 0.02037, 1e-5);
}

TEST(FresnelTest, BrewsterAngleAndGrazingIncidence) {
  const double n = 1.333;
  const double brewster = std::atan(n);
  EXPECT_NEAR(fresnel_reflectance(std::cos(brewster), n).p, 0.0, 1e-15);
  EXPECT_GT(fresnel_reflectance(std::cos(brewster), n).s, 0.05);
  EXPECT_NEAR(fresnel_reflectance(0.0, n).unpolarised(), 1.0, 1e-12);
  EXPECT_NEAR(fresnel_reflectance(0.0, {1.218, 0.0508}).unpolarised(), 1.0, 1e-12);
}

TEST(FresnelTest, DielectricReflectancePlusTransmittanceIsOne) {
  const double n = 1.5;
  for (double theta_deg = 0.0; theta_deg < 89.5; theta_deg += 7.3) {
    const double ci = std::cos(theta_deg * std::numbers::pi / 180.0);
    const double ct = std::sqrt(1.0 - (1.0 - ci * ci) / (n * n));
    // Transmittance from the amplitude transmission coefficients (Born & Wolf 1.5 (21)).
    const double ts = 2 * ci / (ci + n * ct), tp = 2 * ci / (n * ci + ct);
    const double factor = n * ct / ci;
    const Reflectance r = fresnel_reflectance(ci, n);
    EXPECT_NEAR(r.s + factor * ts * ts, 1.0, 1e-12) << theta_deg;
    EXPECT_NEAR(r.p + factor * tp * tp, 1.0, 1e-12) << theta_deg;
  }
}

TEST(FresnelTest, WaterIndexAndEmissivityInTheThermalBands) {
  EXPECT_NEAR(water_refractive_index(10e-6).real(), 1.218, 1e-12);
  EXPECT_NEAR(water_refractive_index(4e-6).imag(), 4.6e-3, 1e-12);
  EXPECT_NEAR(water_refractive_index(0.3e-6).real(), 1.333, 1e-12);  // held below the table
  // LWIR nadir emissivity of water ~0.99, falling towards grazing (0.83 at 75 deg ... ).
  const FresnelTable lwir(water_refractive_index(10e-6));
  EXPECT_NEAR(lwir.emissivity(1.0), 0.9898, 2e-4);
  EXPECT_LT(lwir.emissivity(std::cos(75.0 * std::numbers::pi / 180.0)), 0.9);
  EXPECT_GT(lwir.emissivity(std::cos(75.0 * std::numbers::pi / 180.0)), 0.75);
}

TEST(FresnelTest, TableInterpolatesTheEquations) {
  const std::complex<double> m = water_refractive_index(4e-6);
  const FresnelTable table(m);
  double worst = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double c = i / 1000.0;
    worst = std::max(worst, std::abs(table.reflectance(c) - fresnel_reflectance(c, m).unpolarised()));
  }
  // Linear interpolation over 1024 steps in cos: worst near grazing, where R bends fastest
  // (5e-6 measured).
  EXPECT_LT(worst, 1e-5);
  EXPECT_LT(std::abs(table.reflectance(0.5) - fresnel_reflectance(0.5, m).unpolarised()), 1e-6);
}

}  // namespace
}  // namespace littoral::radiometry
