#pragma once
// The flash ladar's transmitter (docs/design.md, "Flash ladar"): a point source at the sensor whose
// radiant intensity falls off as a Gaussian in the angle phi from the beam axis,
//   I(phi) = I0 exp(-phi^2 / (2 sigma1^2)),
// normalised so that the intensity integrates to the peak power over the whole sphere:
//   I0 = P / Omega,   Omega = 2 pi integral_0^pi exp(-phi^2 / (2 sigma1^2)) sin(phi) dphi,
// which tends to 2 pi sigma1^2 for a narrow beam. Plain C++.

#include <glm/vec3.hpp>

namespace littoral::ladar {

// Omega above (steradians), by adaptive quadrature; sigma_rad > 0.
double gaussian_beam_solid_angle(double sigma_rad);

class GaussianBeam {
 public:
  // peak_power_w >= 0, sigma_rad > 0, axis: any non-zero vector (normalised here).
  GaussianBeam(double peak_power_w, double sigma_rad, const glm::dvec3& axis);

  double peak_power_w() const { return peak_power_w_; }
  double sigma_rad() const { return sigma_rad_; }
  const glm::dvec3& axis() const { return axis_; }
  double on_axis_intensity_w_sr() const { return on_axis_w_sr_; }

  // Angle (radians) between a unit direction and the beam axis, accurate near zero.
  double off_axis_angle(const glm::dvec3& direction) const;
  // Radiant intensity (W/sr) towards a unit direction.
  double intensity_w_sr(const glm::dvec3& direction) const;

 private:
  double peak_power_w_;
  double sigma_rad_;
  glm::dvec3 axis_;
  double on_axis_w_sr_;
};

}  // namespace littoral::ladar
