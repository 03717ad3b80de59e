#include "ocean/dispersion.hpp"

#include "core/check.hpp"

#include <cmath>

namespace littoral::ocean {
namespace {

// tanh(kh) and its use are taken as 1 beyond kh = 20 (tanh differs from 1 by 8e-18 there).
constexpr double kDeepKh = 20.0;

}  // namespace

double angular_frequency(double k, double depth_m) {
  LITTORAL_CHECK(k >= 0.0 && depth_m > 0.0, "k >= 0 and depth > 0");
  if (k == 0.0) return 0.0;  // (and k h would be 0 * inf in deep water)
  const double kh = k * depth_m;
  return std::sqrt(kGravity * k * (kh > kDeepKh ? 1.0 : std::tanh(kh)));
}

double wavenumber(double omega, double depth_m) {
  LITTORAL_CHECK(omega >= 0.0 && depth_m > 0.0, "omega >= 0 and depth > 0");
  const double k_deep = omega * omega / kGravity;
  if (omega == 0.0 || k_deep * depth_m > kDeepKh) return k_deep;
  // Solve f(x) = x tanh(x) - y = 0 for x = k h, y = omega^2 h / g, from Fenton and McKee's
  // (1990) explicit approximation x = y / tanh(y^(3/4))^(2/3).
  const double y = k_deep * depth_m;
  double x = y / std::pow(std::tanh(std::pow(y, 0.75)), 2.0 / 3.0);
  for (int i = 0; i < 50; ++i) {
    const double t = std::tanh(x);
    const double f = x * t - y;
    const double df = t + x * (1.0 - t * t);
    const double step = f / df;
    x -= step;
    if (std::abs(step) <= 1e-15 * x) break;
  }
  return x / depth_m;
}

double phase_speed(double k, double depth_m) {
  LITTORAL_CHECK(k > 0.0, "k > 0");
  return angular_frequency(k, depth_m) / k;
}

double group_speed(double k, double depth_m) {
  LITTORAL_CHECK(k > 0.0, "k > 0");
  const double kh = k * depth_m;
  const double shallow_factor = kh > kDeepKh ? 0.0 : 2.0 * kh / std::sinh(2.0 * kh);
  return 0.5 * phase_speed(k, depth_m) * (1.0 + shallow_factor);
}

double wavenumber_of_phase_speed(double c_mps, double depth_m) {
  LITTORAL_CHECK(depth_m > 0.0, "depth > 0");
  if (!(c_mps > 0.0)) return 0.0;
  const double k_deep = kGravity / (c_mps * c_mps);
  if (k_deep * depth_m > kDeepKh) return k_deep;
  // tanh(x) = s x for x = k h, s = c^2 / (g h) < 1; Newton from the deep-water root 1 / s, which
  // lies above the root (tanh x < 1), where f = tanh x - s x is concave and decreasing: the
  // iterates fall monotonically onto the root.
  const double s = c_mps * c_mps / (kGravity * depth_m);
  if (s >= 1.0 - 1e-12) return 0.0;  // (at sqrt(g h) to rounding)
  double x = 1.0 / s;
  for (int i = 0; i < 100; ++i) {
    const double t = std::tanh(x);
    const double f = t - s * x;
    const double df = (1.0 - t * t) - s;
    const double step = f / df;
    x -= step;
    if (std::abs(step) <= 1e-15 * x) break;
  }
  return x / depth_m;
}

}  // namespace littoral::ocean
