#include "geo/lens_distortion.hpp"

#include <glm/mat2x2.hpp>

#include <algorithm>
#include <cmath>

namespace littoral::geo {

glm::dvec2 distort(const DistortionCoefficients& d, glm::dvec2 p) {
  const double x = p.x, y = p.y, r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
  return {x * radial + 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x),
          y * radial + d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y};
}

namespace {

// d distort / d (x, y), columns d/dx and d/dy.
glm::dmat2 jacobian(const DistortionCoefficients& d, glm::dvec2 p) {
  const double x = p.x, y = p.y, r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
  const double radial_dr2 = d[0] + r2 * (2.0 * d[1] + 3.0 * r2 * d[4]);  // d radial / d r^2
  const double dxdx = radial + 2.0 * x * x * radial_dr2 + 2.0 * d[2] * y + 6.0 * d[3] * x;
  const double dxdy = 2.0 * x * y * radial_dr2 + 2.0 * d[2] * x + 2.0 * d[3] * y;
  const double dydx = 2.0 * x * y * radial_dr2 + 2.0 * d[2] * x + 2.0 * d[3] * y;
  const double dydy = radial + 2.0 * y * y * radial_dr2 + 6.0 * d[2] * y + 2.0 * d[3] * x;
  return glm::dmat2(glm::dvec2(dxdx, dydx), glm::dvec2(dxdy, dydy));
}

}  // namespace

std::optional<glm::dvec2> undistort(const DistortionCoefficients& d, glm::dvec2 target) {
  glm::dvec2 p = target;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const glm::dmat2 j = jacobian(d, p);
    if (std::abs(glm::determinant(j)) < 1e-12) return std::nullopt;  // at the lens's fold
    const glm::dvec2 step = glm::inverse(j) * (distort(d, p) - target);
    p -= step;
    if (glm::dot(step, step) < 1e-32) break;  // Newton's last step: at machine precision
  }
  const glm::dvec2 residual = distort(d, p) - target;
  if (glm::dot(residual, residual) < 1e-24) return p;
  return std::nullopt;
}

}  // namespace littoral::geo
