// Dispersion and spectra against their closed forms.

#include "ocean/dispersion.hpp"
#include "ocean/spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace littoral::ocean {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DispersionTest, DeepAndShallowLimits) {
  for (double k : {0.01, 0.1, 1.0, 10.0}) {
    EXPECT_NEAR(angular_frequency(k), std::sqrt(kGravity * k), 1e-12);
    EXPECT_NEAR(phase_speed(k), std::sqrt(kGravity / k), 1e-9);
    EXPECT_NEAR(group_speed(k), 0.5 * std::sqrt(kGravity / k), 1e-9);
  }
  // Shallow water, kh << 1: c = sqrt(g h) (1 - (kh)^2 / 6), c_g = sqrt(g h) (1 - (kh)^2 / 2),
  // to fourth order in kh.
  const double h = 2.0, k = 0.01, kh = k * h, c0 = std::sqrt(kGravity * h);
  EXPECT_NEAR(phase_speed(k, h), c0 * (1.0 - kh * kh / 6.0), 1e-7 * c0);
  EXPECT_NEAR(group_speed(k, h), c0 * (1.0 - kh * kh / 2.0), 1e-7 * c0);
}

TEST(DispersionTest, WavenumberInvertsTheRelationAtEveryDepth) {
  for (double h : {0.5, 2.0, 10.0, 50.0, 1000.0, kDeep}) {
    for (double k : {1e-4, 0.003, 0.05, 0.5, 5.0, 50.0}) {
      const double omega = angular_frequency(k, h);
      EXPECT_NEAR(wavenumber(omega, h), k, 1e-12 * k + 1e-15) << "h " << h << " k " << k;
    }
  }
  EXPECT_EQ(wavenumber(0.0, 10.0), 0.0);
  EXPECT_EQ(angular_frequency(0.0, kDeep), 0.0);
  EXPECT_EQ(angular_frequency(0.0, 3.0), 0.0);
}

TEST(DispersionTest, WavenumberOfPhaseSpeedInvertsThePhaseSpeed) {
  EXPECT_NEAR(wavenumber_of_phase_speed(5.0), kGravity / 25.0, 1e-15);
  for (const double h : {0.5, 3.0, 20.0, 200.0}) {
    const double c_max = std::sqrt(kGravity * h);
    for (const double fraction : {0.05, 0.3, 0.7, 0.95, 0.999}) {
      const double c = fraction * c_max;
      const double k = wavenumber_of_phase_speed(c, h);
      ASSERT_GT(k, 0.0);
      EXPECT_NEAR(phase_speed(k, h), c, 1e-11 * c) << "h " << h << " c " << c;
    }
    // No gravity wave is as fast as sqrt(g h).
    EXPECT_EQ(wavenumber_of_phase_speed(c_max, h), 0.0);
    EXPECT_EQ(wavenumber_of_phase_speed(1.5 * c_max, h), 0.0);
  }
  EXPECT_EQ(wavenumber_of_phase_speed(0.0, 10.0), 0.0);
}

TEST(PiersonMoskowitzTest, SignificantHeightAndPeakMatchTheClosedForms) {
  for (double u : {5.0, 10.0, 15.0}) {
    const double m0 = zeroth_moment([&](double w) { return pierson_moskowitz(w, u); }, 1e-3, 50.0);
    const double hs = 4.0 * std::sqrt(m0);
    EXPECT_NEAR(hs, 0.209 * u * u / kGravity, 0.002 * hs) << "U " << u;
    EXPECT_NEAR(hs, pierson_moskowitz_hs(u), 1e-6 * hs);
    // Peak: the maximum of S, found on a fine grid, at 0.877 g / U.
    double best = 0.0, argmax = 0.0;
    for (double w = 0.01; w < 5.0; w += 1e-5) {
      const double value = pierson_moskowitz(w, u);
      if (value > best) best = value, argmax = w;
    }
    EXPECT_NEAR(argmax, 0.877 * kGravity / u, 0.002 * argmax);
    EXPECT_NEAR(argmax, pierson_moskowitz_peak(u), 1e-4);
    const double peak_period = 2.0 * kPi / argmax;
    EXPECT_NEAR(peak_period, 2.0 * kPi * u / (0.877 * kGravity), 0.01 * peak_period);
  }
}

TEST(JonswapTest, GammaOneIsThePiersonMoskowitzShapeAndGammaScalesThePeak) {
  JonswapParameters p;
  p.gamma = 1.0;
  const double wp = jonswap_peak(p);
  const double alpha = jonswap_alpha(p);
  for (double w : {0.5 * wp, wp, 2.0 * wp}) {
    const double pm_shape = alpha * kGravity * kGravity / std::pow(w, 5) *
                            std::exp(-1.25 * std::pow(wp / w, 4));
    EXPECT_NEAR(jonswap(w, p), pm_shape, 1e-12 * pm_shape);
  }
  JonswapParameters peaked = p;
  peaked.gamma = 3.3;
  EXPECT_NEAR(jonswap(wp, peaked) / jonswap(wp, p), 3.3, 1e-12);
  EXPECT_NEAR(jonswap(3.0 * wp, peaked) / jonswap(3.0 * wp, p), 1.0, 1e-6);
  // Longer fetch: lower peak frequency, smaller alpha (Hasselmann et al. 1973).
  JonswapParameters longer = p;
  longer.fetch_m *= 8.0;
  EXPECT_NEAR(jonswap_peak(longer), wp / 2.0, 1e-12 * wp);
  EXPECT_LT(jonswap_alpha(longer), alpha);
}

TEST(TmaTest, DepthFactorHasKitaigorodskiisLimits) {
  // Deep water: 1. Shallow: (w sqrt(h/g))^2 / 2.
  EXPECT_NEAR(tma_depth_factor(1.0, 1000.0), 1.0, 1e-12);
  for (double h : {0.5, 1.0, 2.0}) {
    const double w = 0.05;
    const double wh = w * std::sqrt(h / kGravity);
    EXPECT_NEAR(tma_depth_factor(w, h), 0.5 * wh * wh, 0.01 * 0.5 * wh * wh) << "h " << h;
  }
  // Monotone in depth at a fixed frequency, never above 1, and finite at 0.5 m.
  JonswapParameters p;
  double previous = 0.0;
  for (double h : {0.5, 1.0, 3.0, 10.0, 30.0, 100.0}) {
    const double factor = tma_depth_factor(jonswap_peak(p), h);
    EXPECT_GT(factor, previous);
    EXPECT_LE(factor, 1.0 + 1e-12);
    previous = factor;
    EXPECT_TRUE(std::isfinite(tma(jonswap_peak(p), p, h)));
  }
}

TEST(SpreadingTest, IntegratesToOneForEveryExponent) {
  for (double s : {0.5, 1.0, 5.0, 20.0, 200.0}) {
    const double total = zeroth_moment([&](double t) { return spreading(t, s); }, -kPi, kPi);
    EXPECT_NEAR(total, 1.0, 1e-7) << "s " << s;
    EXPECT_GT(spreading(0.0, s), spreading(1.0, s));
  }
  EXPECT_NEAR(spreading(kPi, 2.0), 0.0, 1e-30);   // straight upwind
}

TEST(PhillipsTest, WindAlignedWavesOnlyAndSmallWavesSuppressed) {
  const double u = 10.0;
  EXPECT_EQ(phillips(0.0, 0.0, u, 1.0, 0.0, 1.0, 0.1), 0.0);
  EXPECT_EQ(phillips(0.0, 0.2, u, 1.0, 0.0, 1.0, 0.0), 0.0);   // across the wind
  EXPECT_GT(phillips(0.2, 0.0, u, 1.0, 0.0, 1.0, 0.0), 0.0);
  const double plain = phillips(50.0, 0.0, u, 1.0, 0.0, 1.0, 0.0);
  const double suppressed = phillips(50.0, 0.0, u, 1.0, 0.0, 1.0, 0.05);
  EXPECT_NEAR(suppressed / plain, std::exp(-50.0 * 50.0 * 0.05 * 0.05), 1e-9);
  EXPECT_EQ(phillips(0.2, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0), 0.0);  // no wind, flat sea
}

}  // namespace
}  // namespace littoral::ocean
