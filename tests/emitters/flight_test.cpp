// The puffs' closed-form flight (emitters/flight.hpp) against a fine Runge-Kutta integration of
// dv/dt = (w - v) / tau + a + b0 exp(-t / tau_b) z, and its limits: the terminal velocity, the
// buoyancy's equal-rates case, still air.

#include "emitters/flight.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

namespace littoral::emitters {
namespace {

struct State {
  glm::dvec3 x{0.0}, v{0.0};
};

// Classical RK4 of the flight's ODE from rest at the origin with v0, to time t in n steps.
State integrate(const Flight& f, double t, int n) {
  const auto accel = [&](double time, const glm::dvec3& v) {
    glm::dvec3 a = (f.wind_mps - v) / f.drag_s + f.acceleration_mps2;
    if (f.buoyancy_s > 0.0) a.z += f.buoyancy0_mps2 * std::exp(-time / f.buoyancy_s);
    return a;
  };
  State s{glm::dvec3(0.0), f.velocity0_mps};
  const double h = t / n;
  for (int i = 0; i < n; ++i) {
    const double t0 = i * h;
    const glm::dvec3 k1v = accel(t0, s.v), k1x = s.v;
    const glm::dvec3 k2v = accel(t0 + h / 2, s.v + h / 2 * k1v), k2x = s.v + h / 2 * k1v;
    const glm::dvec3 k3v = accel(t0 + h / 2, s.v + h / 2 * k2v), k3x = s.v + h / 2 * k2v;
    const glm::dvec3 k4v = accel(t0 + h, s.v + h * k3v), k4x = s.v + h * k3v;
    s.v += h / 6 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    s.x += h / 6 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
  }
  return s;
}

void expect_matches_integration(const Flight& f, double t) {
  const State reference = integrate(f, t, 20000);
  EXPECT_LT(glm::length(displacement(f, t) - reference.x), 1e-7 * (1.0 + glm::length(reference.x))) << "t " << t;
  EXPECT_LT(glm::length(velocity(f, t) - reference.v), 1e-7 * (1.0 + glm::length(reference.v))) << "t " << t;
}

Flight hot_puff() {
  Flight f;
  f.velocity0_mps = {1.0, -0.5, 6.0};
  f.wind_mps = {7.0, 2.0, 0.0};
  f.drag_s = 1.5;
  f.buoyancy0_mps2 = 9.80665 * (500.0 - 288.0) / 288.0;
  f.buoyancy_s = 4.0;
  return f;
}

TEST(FlightTest, AHotPuffFollowsItsEquationOfMotion) {
  for (const double t : {0.0, 0.01, 0.5, 3.0, 20.0}) expect_matches_integration(hot_puff(), t);
}

TEST(FlightTest, EqualDragAndCoolingTimesTakeTheLimit) {
  Flight f = hot_puff();
  f.buoyancy_s = f.drag_s;  // c = 0
  for (const double t : {0.2, 2.0, 10.0}) expect_matches_integration(f, t);
  f.buoyancy_s = f.drag_s * (1.0 + 1e-9);  // next to it: the general formula, cancelling
  for (const double t : {0.2, 2.0, 10.0}) expect_matches_integration(f, t);
}

TEST(FlightTest, ADropletFallsAtItsTerminalSpeedInTheWind) {
  Flight f;
  f.velocity0_mps = {3.0, 0.0, 5.0};
  f.wind_mps = {-4.0, 1.0, 0.0};
  f.drag_s = 0.3;
  f.acceleration_mps2 = {0.0, 0.0, -9.80665};
  for (const double t : {0.1, 0.6, 2.0}) expect_matches_integration(f, t);
  const glm::dvec3 terminal = velocity(f, 30.0);
  EXPECT_NEAR(terminal.z, -9.80665 * 0.3, 1e-9);
  EXPECT_NEAR(terminal.x, -4.0, 1e-9);
  EXPECT_NEAR(terminal.y, 1.0, 1e-9);
}

TEST(FlightTest, AtBirthItIsWhereAndAsFastAsLaunched) {
  const Flight f = hot_puff();
  EXPECT_EQ(glm::length(displacement(f, 0.0)), 0.0);
  EXPECT_LT(glm::length(velocity(f, 0.0) - f.velocity0_mps), 1e-12);
}

TEST(FlightTest, ACoolingPuffRisesByTheBuoyancysIntegral) {
  // No wind, no launch speed, fast drag: the rise tends to b0 tau tau_b (the terminal speed b0 tau
  // fading with the excess temperature over tau_b).
  Flight f;
  f.drag_s = 0.01;
  f.buoyancy0_mps2 = 2.0;
  f.buoyancy_s = 5.0;
  EXPECT_NEAR(displacement(f, 200.0).z, 2.0 * 0.01 * 5.0, 1e-4);
}

}  // namespace
}  // namespace littoral::emitters
