// The 6-DOF boat against naval-architecture closed forms: a box barge floats at the
// draft m / (rho L B); its heave period is 2 pi sqrt((m + a33) / (rho g Awp)); the MSS 80 x 20 x
// 6 m box ship has GM = 0.556 m, heave 6.95 s and roll 21.5 s; energy is conserved in calm water
// without damping; and the stiff and extreme cases stay finite and bounded.

#include "vessel/ocean_water.hpp"
#include "vessel/vessel.hpp"

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace littoral::vessel {
namespace {

constexpr double kRho = 1025.0, kG = 9.80665, kPi = std::numbers::pi;

VesselConfig box_config(double l, double b, double d, double mass, double kg) {
  VesselConfig c;
  c.hull = box_hull(l, b, d);
  c.mass_kg = mass;
  c.cog_body = {0.0, 0.0, kg};
  c.inertia_body = gyration_inertia(mass, {0.35 * b, 0.25 * l, 0.25 * l});
  return c;
}

// The body at `draft` (keel below the water), level, at rest.
VesselState floating(const VesselConfig& c, double draft, double roll_rad = 0.0) {
  VesselState s;
  s.position = {0.0, 0.0, c.cog_body.z - draft};
  s.orientation = glm::angleAxis(roll_rad, glm::dvec3(1.0, 0.0, 0.0));
  return s;
}

// Mean period of a signal from its upward zero crossings (linear interpolation).
double period(const std::vector<double>& t, const std::vector<double>& x, double mean) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] < mean && x[i] >= mean) {
      crossings.push_back(t[i - 1] + (mean - x[i - 1]) / (x[i] - x[i - 1]) * (t[i] - t[i - 1]));
    }
  }
  if (crossings.size() < 2) return NAN;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(VesselTest, BoxBargeSettlesAtItsDraft) {
  const double mass = 20000.0;
  VesselConfig c = box_config(10.0, 4.0, 3.0, mass, 1.2);
  Vessel boat(c, floating(c, 0.1));  // dropped in too high
  const CalmWater calm;
  // Quadratic drag damps slowly once the motion is small: the draft is the mean of the last
  // 30 s, where the oscillation left is a few millimetres.
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < 90 * 30; ++i) {
    boat.step(1.0 / 30.0, calm);
    if (i >= 60 * 30) {
      sum += c.cog_body.z - boat.state().position.z;
      ++count;
    }
  }
  EXPECT_NEAR(sum / count / (mass / (kRho * 10.0 * 4.0)), 1.0, 0.005);
  std::printf("box barge: draft %.5f m, closed form %.5f m\n", sum / count, mass / (kRho * 40.0));
  EXPECT_LT(glm::length(boat.state().velocity), 0.05);
}

TEST(VesselTest, HeavePeriodMatchesTheClosedFormWithItsAddedMass) {
  const double mass = 20000.0, a33 = 0.5 * mass;  // the added mass used: half the mass
  VesselConfig c = box_config(10.0, 4.0, 3.0, mass, 1.2);
  c.added_mass_kg = {0.0, 0.0, a33};
  c.damping = false;
  const double draft = mass / (kRho * 40.0);
  Vessel boat(c, floating(c, draft + 0.05));
  const CalmWater calm;
  std::vector<double> t, z;
  for (int i = 0; i < 30 * 30; ++i) {
    boat.step(1.0 / 30.0, calm);
    t.push_back((i + 1) / 30.0);
    z.push_back(boat.state().position.z);
  }
  const double expected = 2.0 * kPi * std::sqrt((mass + a33) / (kRho * kG * 40.0));
  EXPECT_NEAR(period(t, z, c.cog_body.z - draft) / expected, 1.0, 0.05);
  EXPECT_NEAR(period(t, z, c.cog_body.z - draft) / expected, 1.0, 0.01);  // as measured
  std::printf("box barge heave: %.4f s, closed form %.4f s (a33 = 0.5 m)\n",
              period(t, z, c.cog_body.z - draft), expected);
}

// Fossen's MSS box ship: L 80, B 20, draft 6 m, KG 8 m: KB 3 + BM 5.556 - KG 8 = GM 0.556 m;
// heave 6.95 s with a33 = m; roll 21.5 s with r44 = 0.4 B and no roll added mass.
class BoxShipTest : public ::testing::Test {
 protected:
  BoxShipTest() {
    c_ = box_config(80.0, 20.0, 12.0, kRho * 80.0 * 20.0 * 6.0, 8.0);
    c_.inertia_body = gyration_inertia(c_.mass_kg, {0.4 * 20.0, 0.25 * 80.0, 0.25 * 80.0});
    c_.added_mass_kg = {0.0, 0.0, c_.mass_kg};
    c_.damping = false;
  }
  VesselConfig c_;
};

TEST_F(BoxShipTest, MetacentricHeightFromTheRightingMoment) {
  const double heel = 1.0 * kPi / 180.0;
  const Vessel boat(c_, floating(c_, 6.0, heel));
  const HullForces f = hull_forces(c_.hull, boat.pose(), CalmWater(), c_.water, c_.drag, false);
  const double volume = 80.0 * 20.0 * 6.0;
  const double gm = -f.hydrostatic.torque.x / (kRho * kG * f.displaced_volume_m3 * std::sin(heel));
  EXPECT_NEAR(gm, 0.556, 0.556 * 0.02);
  std::printf("MSS box ship: GM %.4f m (0.556)\n", gm);
  // Heeled about G, the box's keel rises a little: the displacement is within 0.1 %.
  EXPECT_NEAR(f.displaced_volume_m3 / volume, 1.0, 1e-3);
}

TEST_F(BoxShipTest, HeaveAndRollPeriods) {
  const CalmWater calm;
  Vessel heave(c_, floating(c_, 6.1));
  Vessel roll(c_, floating(c_, 6.0, 2.0 * kPi / 180.0));
  std::vector<double> t, z, phi;
  for (int i = 0; i < 120 * 30; ++i) {
    heave.step(1.0 / 30.0, calm);
    roll.step(1.0 / 30.0, calm);
    t.push_back((i + 1) / 30.0);
    z.push_back(heave.state().position.z);
    const glm::dvec3 up = roll.state().orientation * glm::dvec3(0.0, 0.0, 1.0);
    phi.push_back(std::atan2(-up.y, up.z));
  }
  EXPECT_NEAR(period(t, z, 8.0 - 6.0), 6.95, 6.95 * 0.05);
  EXPECT_NEAR(period(t, phi, 0.0), 21.5, 21.5 * 0.05);
  std::printf("MSS box ship: heave %.3f s (6.95), roll %.3f s (21.5)\n", period(t, z, 2.0),
              period(t, phi, 0.0));
}

TEST(VesselTest, EnergyIsConservedInCalmWaterWithoutDamping) {
  VesselConfig c = box_config(10.0, 4.0, 3.0, 20000.0, 1.2);
  c.damping = false;
  const double draft = 20000.0 / (kRho * 40.0);
  Vessel boat(c, floating(c, draft + 0.2, 3.0 * kPi / 180.0));
  const CalmWater calm;
  Vessel rest(c, floating(c, draft));
  const double e_rest = rest.calm_water_energy(), e0 = boat.calm_water_energy();
  double worst = 0.0;
  for (int i = 0; i < 20 * 30; ++i) {
    boat.step(1.0 / 30.0, calm);
    worst = std::max(worst, std::abs(boat.calm_water_energy() - e0));
  }
  EXPECT_GT(e0 - e_rest, 1000.0);             // there is energy to keep
  EXPECT_LT(worst / (e0 - e_rest), 0.01);     // kept to 1 %
  std::printf("calm water, no damping, 20 s: energy within %.4f %% of the oscillation's\n",
              100.0 * worst / (e0 - e_rest));
}

bool finite(const VesselState& s) {
  return std::isfinite(s.position.x + s.position.y + s.position.z + s.velocity.x + s.velocity.y +
                       s.velocity.z + s.angular_velocity.x + s.angular_velocity.y +
                       s.angular_velocity.z + s.orientation.w);
}

// A surface that drops 4 m under the boat at t = 1 s (a crest passing): airborne, then a fall.
class DroppingWater final : public WaterSurface {
 public:
  WaterState at(double, double) const override { return {time < 1.0 ? 2.0 : -2.0, glm::dvec3(0.0)}; }
  double time = 0.0;
};

TEST(VesselTest, StiffAndExtremeCasesStayFiniteAndBounded) {
  const CalmWater calm;
  // A 2 kg, 0.5 m box at a 1/30 s frame step settles at its 7.8 mm draft.
  VesselConfig small = box_config(0.5, 0.5, 0.3, 2.0, 0.1);
  Vessel light(small, floating(small, 0.0));
  for (int i = 0; i < 10 * 30; ++i) light.step(1.0 / 30.0, calm);
  ASSERT_TRUE(finite(light.state()));
  EXPECT_NEAR(small.cog_body.z - light.state().position.z, 2.0 / (kRho * 0.25), 0.05 * 0.0078);
  EXPECT_GT(light.last_substeps(), 1);
  // A 100 m ship with a 2 s step; dropped from 5 m; started 5 m under; capsized.
  VesselConfig ship = box_config(100.0, 16.0, 10.0, kRho * 100.0 * 16.0 * 4.0, 4.0);
  std::vector<Vessel> cases{Vessel(ship, floating(ship, 4.0 + 0.5)),
                            Vessel(ship, floating(ship, -5.0)),
                            Vessel(ship, floating(ship, 4.0 + 5.0 + 10.0)),
                            Vessel(ship, floating(ship, 4.0, kPi))};
  for (Vessel& v : cases) {
    for (int i = 0; i < 60; ++i) v.step(i < 10 ? 2.0 : 1.0 / 30.0, calm);
    ASSERT_TRUE(finite(v.state()));
    EXPECT_LT(std::abs(v.state().position.z), 30.0);
    EXPECT_LT(glm::length(v.state().velocity), 30.0);
  }
  // Zero speed at equilibrium stays put.
  Vessel still(ship, floating(ship, 4.0));
  for (int i = 0; i < 300; ++i) still.step(1.0 / 30.0, calm);
  EXPECT_LT(glm::length(still.state().velocity), 1e-6);
  // Airborne off a crest, then falling back in.
  DroppingWater dropping;
  Vessel flying(small, floating(small, 0.0078));
  flying.state().position.z += 2.0;
  for (int i = 0; i < 90; ++i) {
    dropping.time = i / 30.0;
    flying.step(1.0 / 30.0, dropping);
    ASSERT_TRUE(finite(flying.state()));
  }
  EXPECT_NEAR(flying.state().position.z, small.cog_body.z - 2.0 - 0.0078, 0.05);
}

TEST(VesselTest, DegenerateFacetsChangeNothing) {
  const VesselConfig c = box_config(10.0, 4.0, 3.0, 20000.0, 1.2);
  const HullPose pose = Vessel(c, floating(c, 0.3, 0.05)).pose();
  HullPose moving = pose;
  moving.velocity = {2.0, 0.3, -0.5};
  const HullForces clean = hull_forces(c.hull, moving, CalmWater(), c.water, c.drag, true);
  // A repeated vertex and three collinear ones on the submerged bottom: zero-area facets.
  HullMesh degenerate = c.hull;
  const auto mid = static_cast<std::uint32_t>(degenerate.vertices.size());
  degenerate.vertices.push_back(0.5 * (degenerate.vertices[0] + degenerate.vertices[1]));
  degenerate.triangles.push_back({0, 0, 1});
  degenerate.triangles.push_back({0, mid, 1});
  const HullForces with = hull_forces(degenerate, moving, CalmWater(), c.water, c.drag, true);
  EXPECT_EQ(with.hydrostatic.force, clean.hydrostatic.force);
  EXPECT_EQ(with.drag.force, clean.drag.force);
  EXPECT_EQ(with.drag.torque, clean.drag.torque);
}

// In a 10 m/s wind sea (waves of 50-100 m) a small light box rides the surface: its waterline
// follows the ocean's height under it, through the same physics query the renderer's surface
// uses.
TEST(VesselTest, SmallBoxRidesTheOceanSurface) {
  ocean::OceanConfig config;
  config.sea.wind_speed_mps = 10.0;
  config.n = 64;
  config.cascades = 1;
  config.foam = false;
  config.seed = 3;
  ocean::OceanSurface sea(config);
  const OceanWater water(sea);
  VesselConfig c = box_config(2.0, 2.0, 1.0, 400.0, 0.4);
  const double draft = 400.0 / (kRho * 4.0);
  sea.update(0.0);
  VesselState start = floating(c, draft);
  start.position.z += water.at(0.0, 0.0).height_m;
  Vessel boat(c, start);
  double sum2 = 0.0, eta2 = 0.0;
  int count = 0;
  for (int i = 1; i <= 20 * 30; ++i) {
    sea.update(i / 30.0);
    boat.step(1.0 / 30.0, water);
    ASSERT_TRUE(std::isfinite(boat.state().position.z));
    if (i < 5 * 30) continue;  // let the start-up transient pass
    const glm::dvec3 p = boat.state().position;
    const double eta = water.at(p.x, p.y).height_m;
    const double waterline = p.z - c.cog_body.z + draft;  // keel + draft
    sum2 += (waterline - eta) * (waterline - eta);
    eta2 += eta * eta;
    ++count;
  }
  const double rms_error = std::sqrt(sum2 / count), rms_eta = std::sqrt(eta2 / count);
  EXPECT_GT(rms_eta, 0.3);                  // there are waves (Hs ~ 4 x rms)
  EXPECT_LT(rms_error, 0.25 * rms_eta);     // and the box rides them
  std::printf("box in a 10 m/s sea: surface rms %.3f m, waterline - surface rms %.3f m\n", rms_eta,
              rms_error);
}

}  // namespace
}  // namespace littoral::vessel
