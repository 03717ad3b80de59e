// Wave particles (wake/wave_particles.hpp) against closed forms: a source's volume is the sum of
// its particles' envelope volumes and stays so through every subdivision; fronts travel at the
// group speed of their wavelength in deep and finite depth; particles shoal and die at the
// shore; the budget drops the weakest and counts them; a moving source's fronts fill Kelvin's
// wedge in deep water and asin(1/Fr_h) past the critical speed.

#include "wake/wave_particles.hpp"
#include "wake/wake_metrics.hpp"

#include "ocean/dispersion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace littoral::wake {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStep = 1.0 / 30.0;

WakeConfig lossless() {
  WakeConfig c;
  c.eddy_viscosity_m2_s = 0.0;
  c.min_volume_m3 = 1e-9;
  c.max_age_s = 1e9;
  return c;
}

WakeSource ring(double volume, double wavelength) {
  WakeSource s;
  s.volume_m3 = volume;
  s.rest_wavelength_m = wavelength;
  return s;
}

TEST(WaveParticlesTest, ParticlesCarryTheSourcesVolumeThroughEverySplit) {
  WaveParticles wake(lossless());
  WakeSource moving;
  moving.volume_m3 = -0.7;
  moving.vx_mps = 6.0;
  moving.side_x = 0.0, moving.side_y = -1.0;
  wake.launch({ring(2.5, 12.0), moving});
  // What a direction has not launched yet (its packets would overlap too much) is pending.
  EXPECT_NEAR(wake.volume_m3() + wake.pending_m3(), 2.5 - 0.7, 1e-12);
  EXPECT_NEAR(wake.counters().launched_m3 + wake.pending_m3(), 1.8, 1e-12);
  EXPECT_NEAR(wake.counters().launched_abs_m3 + wake.pending_abs_m3(), 3.2, 1e-12);
  EXPECT_GT(wake.pending_abs_m3(), 0.0);  // the long waves of the fan wait for more volume
  EXPECT_LT(wake.pending_abs_m3(), 0.7);  // the short ones launched at once
  for (int i = 0; i < 900; ++i) wake.step(kStep);
  EXPECT_GT(wake.counters().split, 20u);
  EXPECT_NEAR(wake.volume_m3() + wake.pending_m3(), 1.8, 1e-9);
}

TEST(WaveParticlesTest, FrontsTravelAtTheGroupSpeedInDeepAndShallowWater) {
  for (const double depth : {ocean::kDeep, 4.0}) {
    WaveParticles wake(lossless(), [depth](double, double) { return depth; });
    const double wavelength = 20.0;
    wake.launch({ring(1.0, wavelength)});
    const double k0 = 2.0 * kPi / wavelength;
    const double cg = ocean::group_speed(k0, depth);
    const double t = 40.0;
    for (int i = 0; i < 1200; ++i) wake.step(kStep);
    ASSERT_FALSE(wake.particles().empty());
    for (const Particle& p : wake.particles()) {
      EXPECT_NEAR(std::hypot(p.x, p.y), cg * t, 1e-6 * cg * t) << "depth " << depth;
      // Only the half ring to the source's side (+y here).
      EXPECT_GT(p.y, 0.0);
    }
    EXPECT_GT(wake.count(0), 12u);  // split
  }
}

// A beach rising to the shore at x = 100 m (10 m deep seaward of the source): the particles
// running at it shoal (their amplitude grows as sqrt(c_g0 / c_g) while the group speed falls)
// and die there; those running out to sea keep theirs. A volume floor above a third of the
// launch volume keeps them from splitting until they shoal.
TEST(WaveParticlesTest, ParticlesShoalAndDieAtTheShore) {
  const auto depth = [](double x, double) { return x < 0.0 ? 10.0 : 10.0 - 0.1 * x; };
  WakeSource shoreward = ring(5.0, 15.0);
  shoreward.side_x = 1.0, shoreward.side_y = 0.0;
  WakeSource seaward = shoreward;
  seaward.side_x = -1.0;
  WakeConfig config = lossless();
  {
    WaveParticles probe(config);
    probe.launch({shoreward});
    const Particle& p = probe.particles().front();
    config.min_volume_m3 = 0.5 * std::abs(envelope_volume(p.amplitude, p.radius));
  }
  WaveParticles wake(config, depth);
  wake.launch({shoreward, seaward});
  const double a0 = std::abs(wake.particles().front().amplitude);
  double shoreward_peak = 0.0;
  for (int i = 0; i < 3000; ++i) {
    wake.step(kStep);
    for (const Particle& p : wake.particles()) {
      ASSERT_LT(p.x, 100.0 + 2.0 + p.group_speed * kStep);  // depth looked up each 2 m
      if (p.x > 0.0) shoreward_peak = std::max(shoreward_peak, std::abs(p.amplitude));
    }
  }
  EXPECT_GT(wake.counters().died_shore, 0u);
  EXPECT_GT(shoreward_peak, 1.3 * a0);
  ASSERT_FALSE(wake.particles().empty());
  for (const Particle& p : wake.particles()) {
    EXPECT_LT(p.dx, 0.5);  // those heading for the shore within 60 degrees are gone
    if (p.x < 0.0) {
      EXPECT_NEAR(std::abs(p.amplitude), a0, 1e-12);  // the seaward ones as launched
    }
  }
}

TEST(WaveParticlesTest, TheBudgetDropsTheWeakestAndCountsThem) {
  WakeConfig config = lossless();
  config.max_particles = 50;
  config.directions = 4;  // 8 a ring: 24 at launch, within the budget until they split
  config.min_volume_m3 = 1e-4;  // the weak ring's particles (1.25e-4 m^3) live but cannot split
  WaveParticles wake(config);
  wake.launch({ring(1.0, 10.0), ring(0.001, 10.0), ring(-3.0, 10.0)});
  const auto per_ring = static_cast<std::size_t>(2 * config.directions);
  EXPECT_EQ(wake.particles().size(), 3 * per_ring);
  const double weak = std::abs(wake.particles()[per_ring].amplitude);
  for (int i = 0; i < 1800 && wake.counters().died_budget < per_ring; ++i) wake.step(kStep);
  EXPECT_TRUE(wake.budget_bound());
  EXPECT_LE(wake.particles().size(), 50u);
  // The weak ring went first.
  for (const Particle& p : wake.particles()) EXPECT_GT(std::abs(p.amplitude), weak);
  EXPECT_EQ(wake.counters().died_budget + wake.particles().size(),
            wake.counters().launched + wake.counters().split);
}

// Damping follows exp(-2 nu k^2 t) exactly for an unsplit particle.
TEST(WaveParticlesTest, ViscousDampingIsExponentialInTheWavenumberSquared) {
  WakeConfig config = lossless();
  config.eddy_viscosity_m2_s = 0.02;
  WaveParticles wake(config);
  wake.launch({ring(1.0, 8.0)});
  const double a0 = wake.particles().front().amplitude;
  for (int i = 0; i < 30; ++i) wake.step(kStep);
  const double k = 2.0 * kPi / 8.0;
  EXPECT_NEAR(wake.particles().front().amplitude, a0 * std::exp(-2.0 * 0.02 * k * k * 1.0), 1e-12);
}

// The surface sums the particles: at a particle's centre, with nothing near, its amplitude times
// cos(phase); nothing beyond its radius.
TEST(WaveParticlesTest, TheSurfaceIsTheSumOfThePackets) {
  WaveParticles wake(lossless());
  wake.launch({ring(1.0, 10.0)});
  const Particle p = wake.particles()[5];
  double expected = 0.0;
  for (const Particle& q : wake.particles()) {
    const double d = std::hypot(q.x - p.x, q.y - p.y);
    if (d < q.radius) expected += q.amplitude * 0.5 * (1.0 + std::cos(kPi * d / q.radius));
  }
  EXPECT_NEAR(wake.at(p.x, p.y).height_m, expected, 1e-15);  // phase 0 at launch
  EXPECT_EQ(wake.at(500.0, 500.0).height_m, 0.0);
  // The owner's young particles are skipped on request.
  EXPECT_EQ(wake.at(p.x, p.y, 0, 1.0).height_m, 0.0);
  EXPECT_NEAR(wake.at(p.x, p.y, 1, 1.0).height_m, expected, 1e-15);
}

}  // namespace
}  // namespace littoral::wake

namespace littoral::wake {
namespace {

// A 10 m slender hull at 4 m/s (length Froude number 0.40) unless a test says otherwise.
SlenderHullRun hull_run(double speed, double time) {
  SlenderHullRun run;
  run.speed_mps = speed;
  run.time_s = time;
  return run;
}

double bow_of(const SlenderHullRun& run) { return run.speed_mps * run.time_s + 0.5 * run.length_m; }

HeightField field(const WaveParticles& wake) {
  return [&wake](double x, double y) { return wake.at(x, y).height_m; };
}

TEST(WaveParticlesKelvinTest, DeepWaterWakeStandsAtKelvinsAngleWithTheTransverseWavelength) {
  const SlenderHullRun hull = hull_run(4.0, 100.0);
  const WaveParticles wake = run_slender_hull(hull, WakeConfig{});
  const double bow = bow_of(hull);
  const double wavelength = 2.0 * kPi * hull.speed_mps * hull.speed_mps / ocean::kGravity;
  const double angle = envelope_angle_deg(field(wake), bow, wavelength, 150.0, 250.0);
  std::printf("cusp %.2f deg, particles %zu\n", angle, wake.particles().size());
  EXPECT_NEAR(angle, std::asin(1.0 / 3.0) * 180.0 / kPi, 1.5);
  const double measured = track_wavelength_m(field(wake), bow, 20.0, 120.0);
  std::printf("track wavelength %.3f m against %.3f\n", measured, wavelength);
  EXPECT_NEAR(measured, wavelength, 0.05 * wavelength);
}

}  // namespace
}  // namespace littoral::wake

namespace littoral::wake {
namespace {

// Past the critical speed (depth Froude number U / sqrt(g h) = 1.3) no wave can keep up along the
// track: the fan keeps only directions at least acos(1 / Fr_h) off it, so no transverse waves,
// and the fronts' envelope, their group fronts, stands at asin(1 / Fr_h) from the track.
TEST(WaveParticlesKelvinTest, SupercriticalWakeHasNoTransverseWavesAndItsWedgeAtAsinOfOneOverFroude) {
  const SlenderHullRun hull = hull_run(8.0, 40.0);
  const double froude = 1.3;
  const double depth = hull.speed_mps * hull.speed_mps / (ocean::kGravity * froude * froude);
  const WaveParticles wake = run_slender_hull(hull, WakeConfig{}, [depth](double, double) { return depth; });
  const double critical = std::acos(1.0 / froude);
  double widest = 0.0;
  const double bow = bow_of(hull);
  for (const Particle& p : wake.particles()) {
    EXPECT_GT(std::acos(std::abs(p.dx)), critical - p.spread) << p.dx;
    const double behind = bow - p.x;
    if (behind > 50.0) widest = std::max(widest, std::atan2(std::abs(p.y), behind));
  }
  std::printf("widest front %.2f deg against %.2f\n", widest * 180.0 / kPi,
              std::asin(1.0 / froude) * 180.0 / kPi);
  EXPECT_NEAR(widest * 180.0 / kPi, std::asin(1.0 / froude) * 180.0 / kPi, 2.0);
}

// Just below the critical speed (Fr_h = 0.9) the wake is wider than Kelvin's.
TEST(WaveParticlesKelvinTest, NearCriticalWakeIsWiderThanKelvins) {
  const SlenderHullRun hull = hull_run(6.0, 60.0);
  const double depth = hull.speed_mps * hull.speed_mps / (ocean::kGravity * 0.81);
  const WaveParticles wake = run_slender_hull(hull, WakeConfig{}, [depth](double, double) { return depth; });
  const double wavelength = 2.0 * kPi / ocean::wavenumber_of_phase_speed(hull.speed_mps, depth);
  const double angle = envelope_angle_deg(field(wake), bow_of(hull), wavelength, 100.0, 200.0);
  std::printf("near-critical wedge %.2f deg\n", angle);
  EXPECT_GT(angle, std::asin(1.0 / 3.0) * 180.0 / kPi + 3.0);
}

}  // namespace
}  // namespace littoral::wake

namespace littoral::wake {
namespace {

// The surface's slopes are its height's derivatives (central differences on a moving source's
// wake, where packets of many wavelengths overlap).
TEST(WaveParticlesTest, SlopesAreTheHeightsDerivatives) {
  SlenderHullRun run;
  run.time_s = 20.0;
  const WaveParticles wake = run_slender_hull(run, WakeConfig{});
  const WakeBounds b = wake.bounds();
  ASSERT_FALSE(b.empty());
  const double h = 1e-4;
  int checked = 0;
  for (double x = 20.0; x < 80.0; x += 7.3) {
    for (double y = -20.0; y < 20.0; y += 3.1) {
      const WakeSample s = wake.at(x, y);
      const double dx = (wake.at(x + h, y).height_m - wake.at(x - h, y).height_m) / (2.0 * h);
      const double dy = (wake.at(x, y + h).height_m - wake.at(x, y - h).height_m) / (2.0 * h);
      EXPECT_NEAR(s.slope_x, dx, 1e-6 + 1e-4 * std::abs(dx)) << x << ", " << y;
      EXPECT_NEAR(s.slope_y, dy, 1e-6 + 1e-4 * std::abs(dy)) << x << ", " << y;
      if (s.height_m != 0.0) ++checked;
      EXPECT_GE(x, b.x0);
    }
  }
  EXPECT_GT(checked, 50);
}

}  // namespace
}  // namespace littoral::wake
