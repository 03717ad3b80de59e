// The sea state as a wavenumber spectrum, against the frequency spectra's closed forms.

#include "ocean/dispersion.hpp"
#include "ocean/sea_state.hpp"
#include "ocean/spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace littoral::ocean {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(SeaStateTest, WavenumberBandVarianceIsTheFrequencySpectrumsMoment) {
  SeaState sea;
  sea.model = SpectrumModel::kPiersonMoskowitz;
  for (double u : {5.0, 10.0, 15.0}) {
    sea.wind_speed_mps = u;
    const double hs = 4.0 * std::sqrt(band_variance(sea, kDeep, 1e-6, 1e3));
    EXPECT_NEAR(hs, 0.209 * u * u / kGravity, 0.003 * hs) << "U " << u;
  }
  sea.model = SpectrumModel::kJonswap;
  sea.wind_speed_mps = 10.0;
  const JonswapParameters p{10.0, sea.fetch_m, sea.gamma};
  const double m0_omega = zeroth_moment([&](double w) { return jonswap(w, p); }, 1e-3, 60.0, 1e-13);
  EXPECT_NEAR(band_variance(sea, kDeep, 1e-6, 1e3), m0_omega, 1e-6 * m0_omega);
  // At 10 m depth the TMA spectrum in k integrates to the TMA spectrum in omega.
  sea.model = SpectrumModel::kTma;
  const double m0_tma = zeroth_moment([&](double w) { return tma(w, p, 10.0); }, 1e-3, 60.0, 1e-13);
  EXPECT_NEAR(band_variance(sea, 10.0, 1e-6, 1e3), m0_tma, 1e-6 * m0_tma);
}

TEST(SeaStateTest, DirectionalSpectrumIntegratesOverDirectionToTheOmnidirectionalOne) {
  for (SpectrumModel model : {SpectrumModel::kPhillips, SpectrumModel::kJonswap}) {
    SeaState sea;
    sea.model = model;
    sea.wind_from_deg = 33.0;
    for (double k : {0.05, 0.2, 1.0}) {
      // Integral of F k dtheta, midpoint rule on a fine circle.
      const int steps = 20000;
      double sum = 0.0;
      for (int i = 0; i < steps; ++i) {
        const double theta = (i + 0.5) * 2.0 * kPi / steps;
        sum += directional_spectrum(sea, k * std::cos(theta), k * std::sin(theta), kDeep) * k;
      }
      sum *= 2.0 * kPi / steps;
      const double e = omnidirectional_spectrum(sea, k, kDeep);
      EXPECT_NEAR(sum, e, 1e-5 * e) << to_string(model) << " k " << k;
    }
  }
}

TEST(SeaStateTest, WavesRunDownwind) {
  SeaState sea;
  sea.wind_from_deg = 270.0;  // a west wind blows towards the east (+x)
  const WindDirection w = wind_direction(sea);
  EXPECT_NEAR(w.x, 1.0, 1e-12);
  EXPECT_NEAR(w.y, 0.0, 1e-12);
  EXPECT_GT(directional_spectrum(sea, 0.2, 0.0, kDeep), 100.0 * directional_spectrum(sea, -0.2, 0.0, kDeep));
  sea.model = SpectrumModel::kPhillips;
  EXPECT_EQ(directional_spectrum(sea, -0.2, 0.0, kDeep), 0.0);
  EXPECT_GT(directional_spectrum(sea, 0.2, 0.0, kDeep), 0.0);
}

TEST(SeaStateTest, ShoalingFollowsGreensLawInShallowWater) {
  for (double k : {0.01, 0.1, 1.0}) EXPECT_NEAR(shoaling_coefficient(k, kDeep), 1.0, 1e-12);
  EXPECT_NEAR(shoaling_coefficient(2.0, 1000.0), 1.0, 1e-9);
  // kh << 1: Ks = (4 k0 h)^(-1/4), k0 = omega^2 / g the deep-water wavenumber.
  const double h = 1.0, k = 0.002;
  const double omega = angular_frequency(k, h), k0 = omega * omega / kGravity;
  const double green = std::pow(4.0 * k0 * h, -0.25);
  EXPECT_NEAR(shoaling_coefficient(k, h), green, 2e-6 * green);
  // The known minimum, 0.913 near k h = 1.19.
  double lowest = 10.0;
  for (double kh = 0.5; kh < 2.5; kh += 1e-4) lowest = std::min(lowest, shoaling_coefficient(kh, 1.0));
  EXPECT_NEAR(lowest, 0.913, 0.001);
}

TEST(SeaStateTest, FlatSeaHasNoEnergy) {
  SeaState sea;
  sea.wind_speed_mps = 0.0;
  EXPECT_EQ(peak_frequency(sea), 0.0);
  EXPECT_EQ(band_variance(sea, kDeep, 1e-3, 10.0), 0.0);
  EXPECT_EQ(directional_spectrum(sea, 0.1, 0.1, 5.0), 0.0);
}

}  // namespace
}  // namespace littoral::ocean
