// The drawn sea's sampling rule against a sinusoid interpolated between its samples.

#include "ocean/drawn_relief.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace littoral::ocean {
namespace {

// Variance of sin(2 pi x / lambda + phase) drawn by linear interpolation between samples h
// apart, over many phases and a whole number of wavelengths, over the sinusoid's own (1 / 2).
double interpolated_variance(double h, double lambda) {
  constexpr int kPhases = 64, kPoints = 20'000;
  const double pi = std::numbers::pi, length = 50.0 * lambda;
  double sum = 0.0;
  for (int p = 0; p < kPhases; ++p) {
    const double phase = 2.0 * pi * (p + 0.5) / kPhases;
    auto wave = [&](double x) { return std::sin(2.0 * pi * x / lambda + phase); };
    double square = 0.0;
    for (int i = 0; i < kPoints; ++i) {
      const double x = length * (i + 0.5) / kPoints, cell = std::floor(x / h), t = x / h - cell;
      const double drawn = (1.0 - t) * wave(cell * h) + t * wave((cell + 1.0) * h);
      square += drawn * drawn;
    }
    sum += square / kPoints;
  }
  return sum / kPhases / 0.5;
}

TEST(DrawnReliefTest, TheClosedFormIsTheInterpolatedSinusoidsVariance) {
  for (const double cells_a_wave : {2.0, 3.0, 4.0, 8.0, 16.0, 32.0}) {
    const double lambda = 90.0, h = lambda / cells_a_wave;
    EXPECT_NEAR(interpolated_variance_fraction(h, lambda), interpolated_variance(h, lambda), 2e-3)
        << cells_a_wave << " cells a wave";
  }
  EXPECT_NEAR(interpolated_variance_fraction(0.5, 1.0), 1.0 / 3.0, 1e-15);  // the Nyquist limit
}

TEST(DrawnReliefTest, TheLevelsKeepTheirStatedShareOfThePeakWavesVariance) {
  SeaState sea;
  sea.wind_speed_mps = 12.0;
  const double lambda = peak_wavelength(sea);
  EXPECT_DOUBLE_EQ(relief_cell_m(sea), lambda / 16.0);
  EXPECT_DOUBLE_EQ(range_step_cell_m(sea), lambda / 32.0);
  EXPECT_NEAR(interpolated_variance_fraction(relief_cell_m(sea), lambda), 0.975, 5e-4);
  EXPECT_NEAR(interpolated_variance_fraction(range_step_cell_m(sea), lambda), 0.994, 5e-4);
  sea.wind_speed_mps = 0.0;
  EXPECT_EQ(relief_cell_m(sea), 0.0);
  EXPECT_EQ(range_step_cell_m(sea), 0.0);
}

}  // namespace
}  // namespace littoral::ocean
