#include "ladar/beam.hpp"

#include "core/check.hpp"
#include "core/quadrature.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace littoral::ladar {

double gaussian_beam_solid_angle(double sigma_rad) {
  LITTORAL_CHECK(sigma_rad > 0.0, "a positive beam width");
  const double s2 = 2.0 * sigma_rad * sigma_rad;
  const auto integrand = [s2](double phi) { return std::exp(-phi * phi / s2) * std::sin(phi); };
  // Beyond 12 sigma the integrand is below e^-72: integrate where it lives, to 1e-12 relative.
  const double upper = std::min(std::numbers::pi, 12.0 * sigma_rad);
  const double scale = sigma_rad * sigma_rad;
  return 2.0 * std::numbers::pi * adaptive_simpson(integrand, 0.0, upper, 1e-13 * scale);
}

GaussianBeam::GaussianBeam(double peak_power_w, double sigma_rad, const glm::dvec3& axis)
    : peak_power_w_(peak_power_w), sigma_rad_(sigma_rad) {
  LITTORAL_CHECK(peak_power_w >= 0.0, "a non-negative peak power");
  LITTORAL_CHECK(glm::length(axis) > 0.0, "a beam axis");
  axis_ = glm::normalize(axis);
  on_axis_w_sr_ = peak_power_w / gaussian_beam_solid_angle(sigma_rad);
}

double GaussianBeam::off_axis_angle(const glm::dvec3& direction) const {
  // atan2(|a x d|, a . d): exact near 0 and pi, unlike acos.
  return std::atan2(glm::length(glm::cross(axis_, direction)), glm::dot(axis_, direction));
}

double GaussianBeam::intensity_w_sr(const glm::dvec3& direction) const {
  const double phi = off_axis_angle(direction);
  return on_axis_w_sr_ * std::exp(-phi * phi / (2.0 * sigma_rad_ * sigma_rad_));
}

}  // namespace littoral::ladar
