// The Gaussian beam against its closed forms: the narrow-beam solid angle 2 pi sigma^2, the
// total power over the sphere, the e^-1/2 point at one sigma, and accurate small angles.

#include "ladar/beam.hpp"

#include "core/quadrature.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace littoral::ladar {
namespace {

glm::dvec3 at_angle(double phi) { return {std::sin(phi), 0.0, -std::cos(phi)}; }

TEST(BeamTest, NarrowBeamSolidAngleIsTwoPiSigmaSquared) {
  for (const double sigma : {1e-4, 1e-3, 1e-2}) {
    const double expected = 2.0 * std::numbers::pi * sigma * sigma;
    // The next term of the series is -(2/3) pi sigma^4 (sin phi = phi - phi^3 / 6).
    EXPECT_NEAR(gaussian_beam_solid_angle(sigma) / expected, 1.0 - sigma * sigma / 3.0, 1e-9)
        << sigma;
  }
}

TEST(BeamTest, WideBeamSolidAngleMatchesAPlainRiemannSum) {
  const double sigma = 1.0;  // radians: the Gaussian reaches the back of the sphere
  constexpr int kSteps = 200000;
  double sum = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const double phi = (i + 0.5) * std::numbers::pi / kSteps;
    sum += std::exp(-phi * phi / 2.0) * std::sin(phi);
  }
  const double expected = 2.0 * std::numbers::pi * sum * std::numbers::pi / kSteps;
  EXPECT_NEAR(gaussian_beam_solid_angle(sigma), expected, 1e-8 * expected);
}

TEST(BeamTest, IntensityIntegratesToThePeakPower) {
  const GaussianBeam beam(2.0e6, 0.03, glm::dvec3(0.0, 0.0, -1.0));
  // Over [0, 20 sigma]: beyond it the intensity is below e^-200 of the peak (a quadrature over
  // [0, pi] would not see the narrow peak in its first samples).
  const double total = 2.0 * std::numbers::pi *
                       adaptive_simpson([&](double phi) {
                         return beam.intensity_w_sr(at_angle(phi)) * std::sin(phi);
                       }, 0.0, 20.0 * 0.03, 1e-3);
  EXPECT_NEAR(total, 2.0e6, 1e-6 * 2.0e6);
}

TEST(BeamTest, ProfileIsGaussianInTheOffAxisAngle) {
  const double sigma = 0.02;
  const GaussianBeam beam(1.0, sigma, glm::dvec3(0.0, 0.0, -5.0));  // any length: normalised
  const double peak = beam.on_axis_intensity_w_sr();
  EXPECT_DOUBLE_EQ(beam.intensity_w_sr(at_angle(0.0)), peak);
  EXPECT_NEAR(beam.intensity_w_sr(at_angle(sigma)) / peak, std::exp(-0.5), 1e-12);
  EXPECT_NEAR(beam.intensity_w_sr(at_angle(3.0 * sigma)) / peak, std::exp(-4.5), 1e-12);
  // Symmetric about the axis.
  EXPECT_NEAR(beam.intensity_w_sr(glm::normalize(glm::dvec3(0.0, 0.01, -1.0))),
              beam.intensity_w_sr(glm::normalize(glm::dvec3(-0.01, 0.0, -1.0))), 1e-12 * peak);
}

TEST(BeamTest, SmallOffAxisAnglesAreAccurate) {
  const GaussianBeam beam(1.0, 0.01, glm::dvec3(0.0, 0.0, -1.0));
  EXPECT_NEAR(beam.off_axis_angle(at_angle(1e-9)), 1e-9, 1e-20);
  EXPECT_NEAR(beam.off_axis_angle(at_angle(std::numbers::pi - 1e-9)), std::numbers::pi - 1e-9,
              1e-15);
}

}  // namespace
}  // namespace littoral::ladar
