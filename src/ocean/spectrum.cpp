#include "ocean/spectrum.hpp"

#include "core/check.hpp"
#include "ocean/dispersion.hpp"

#include <cmath>
#include <numbers>

namespace littoral::ocean {
namespace {

constexpr double kPmAlpha = 8.1e-3;
constexpr double kPmBeta = 0.74;

}  // namespace

double pierson_moskowitz(double omega, double wind_speed_mps) {
  if (omega <= 0.0 || wind_speed_mps <= 0.0) return 0.0;
  const double w0 = kGravity / wind_speed_mps;
  const double r = w0 / omega;
  return kPmAlpha * kGravity * kGravity / std::pow(omega, 5) * std::exp(-kPmBeta * r * r * r * r);
}

double pierson_moskowitz_peak(double wind_speed_mps) {
  LITTORAL_CHECK(wind_speed_mps > 0.0, "wind speed > 0");
  return kGravity / wind_speed_mps * std::pow(4.0 * kPmBeta / 5.0, 0.25);
}

double pierson_moskowitz_hs(double wind_speed_mps) {
  return 2.0 * std::sqrt(kPmAlpha / kPmBeta) * wind_speed_mps * wind_speed_mps / kGravity;
}

double jonswap_alpha(const JonswapParameters& p) {
  return 0.076 * std::pow(p.wind_speed_mps * p.wind_speed_mps / (p.fetch_m * kGravity), 0.22);
}

double jonswap_peak(const JonswapParameters& p) {
  LITTORAL_CHECK(p.wind_speed_mps > 0.0 && p.fetch_m > 0.0, "wind speed and fetch > 0");
  return 22.0 * std::cbrt(kGravity * kGravity / (p.wind_speed_mps * p.fetch_m));
}

double jonswap(double omega, const JonswapParameters& p) {
  if (omega <= 0.0 || p.wind_speed_mps <= 0.0) return 0.0;
  const double wp = jonswap_peak(p);
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double d = (omega - wp) / (sigma * wp);
  const double r = std::exp(-0.5 * d * d);
  const double q = wp / omega;
  return jonswap_alpha(p) * kGravity * kGravity / std::pow(omega, 5) *
         std::exp(-1.25 * q * q * q * q) * std::pow(p.gamma, r);
}

double tma_depth_factor(double omega, double depth_m) {
  if (omega <= 0.0) return 0.0;
  const double k = wavenumber(omega, depth_m);
  return std::pow(omega, 5) / (2.0 * kGravity * kGravity * k * k * k * group_speed(k, depth_m));
}

double tma(double omega, const JonswapParameters& p, double depth_m) {
  return jonswap(omega, p) * tma_depth_factor(omega, depth_m);
}

double spreading(double theta_rad, double s) {
  LITTORAL_CHECK(s > 0.0, "spreading exponent > 0");
  // N(s) is 1 / the integral of cos^(2s)(theta/2) over [-pi, pi], in log form for large s; the
  // integral of cos^(2s)(theta/2) over [-pi, pi] is 2 sqrt(pi) Gamma(s + 1/2) / Gamma(s + 1).
  const double log_norm = std::lgamma(s + 1.0) - std::lgamma(s + 0.5) -
                          std::log(2.0 * std::sqrt(std::numbers::pi));
  const double c = std::abs(std::cos(0.5 * theta_rad));
  if (c == 0.0) return 0.0;
  return std::exp(log_norm + 2.0 * s * std::log(c));
}

double phillips(double kx, double ky, double wind_speed_mps, double wind_dir_x, double wind_dir_y,
                double amplitude, double suppression_m) {
  const double k2 = kx * kx + ky * ky;
  if (k2 == 0.0 || wind_speed_mps <= 0.0) return 0.0;
  const double big_l = wind_speed_mps * wind_speed_mps / kGravity;
  const double dir_norm = std::hypot(wind_dir_x, wind_dir_y);
  const double cosine = (kx * wind_dir_x + ky * wind_dir_y) / (std::sqrt(k2) * dir_norm);
  return amplitude * std::exp(-1.0 / (k2 * big_l * big_l)) / (k2 * k2) * cosine * cosine *
         std::exp(-k2 * suppression_m * suppression_m);
}

}  // namespace littoral::ocean
