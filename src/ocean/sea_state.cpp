#include "ocean/sea_state.hpp"

#include "ocean/dispersion.hpp"
#include "ocean/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace littoral::ocean {
namespace {

constexpr double kPi = std::numbers::pi;

JonswapParameters jonswap_parameters(const SeaState& sea) {
  return {sea.wind_speed_mps, sea.fetch_m, sea.gamma};
}

// S(omega) of a frequency model in deep water (TMA: JONSWAP; its depth factor comes later).
double frequency_spectrum(const SeaState& sea, double omega) {
  switch (sea.model) {
    case SpectrumModel::kPiersonMoskowitz: return pierson_moskowitz(omega, sea.wind_speed_mps);
    case SpectrumModel::kJonswap:
    case SpectrumModel::kTma: return jonswap(omega, jonswap_parameters(sea));
    case SpectrumModel::kPhillips: break;
  }
  return 0.0;
}

// D(theta), theta from the direction the wind blows towards; integrates to 1 over the circle.
double direction_factor(const SeaState& sea, double cos_theta, double theta) {
  if (sea.model == SpectrumModel::kPhillips) {
    // Tessendorf's |k^ . w^|^2, kept to the half plane downwind (so no wave runs against the
    // wind) and doubled so that the variance is unchanged: (2 / pi) cos^2 over |theta| < pi / 2.
    return cos_theta > 0.0 ? 2.0 / kPi * cos_theta * cos_theta : 0.0;
  }
  return spreading(theta, sea.spreading_s);
}

}  // namespace

std::string_view to_string(SpectrumModel model) {
  switch (model) {
    case SpectrumModel::kPhillips: return "phillips";
    case SpectrumModel::kPiersonMoskowitz: return "pierson-moskowitz";
    case SpectrumModel::kJonswap: return "jonswap";
    case SpectrumModel::kTma: return "tma";
  }
  return "?";
}

WindDirection wind_direction(const SeaState& sea) {
  // Blowing towards the azimuth opposite to where it comes from.
  const double towards = (sea.wind_from_deg + 180.0) * kPi / 180.0;
  return {std::sin(towards), std::cos(towards)};
}

double peak_frequency(const SeaState& sea) {
  if (sea.wind_speed_mps <= 0.0) return 0.0;
  if (sea.model == SpectrumModel::kJonswap || sea.model == SpectrumModel::kTma) {
    return jonswap_peak(jonswap_parameters(sea));
  }
  return pierson_moskowitz_peak(sea.wind_speed_mps);
}

double peak_wavelength(const SeaState& sea) {
  const double wp = peak_frequency(sea);
  return wp > 0.0 ? 2.0 * kPi * kGravity / (wp * wp) : 0.0;
}

double shoaling_coefficient(double k, double depth_m) {
  if (k <= 0.0) return 1.0;
  const double omega = angular_frequency(k, depth_m);
  const double deep_group_speed = 0.5 * kGravity / omega;
  return std::sqrt(deep_group_speed / group_speed(k, depth_m));
}

double omnidirectional_spectrum(const SeaState& sea, double k, double depth_m) {
  if (k <= 0.0 || sea.wind_speed_mps <= 0.0) return 0.0;
  if (sea.model == SpectrumModel::kPhillips) {
    const double big_l = sea.wind_speed_mps * sea.wind_speed_mps / kGravity;
    const double l = sea.phillips_suppression_m;
    return kPi * sea.phillips_amplitude * std::exp(-1.0 / (k * k * big_l * big_l) - k * k * l * l) /
           (k * k * k);
  }
  const double omega = angular_frequency(k, depth_m);
  const double cg = group_speed(k, depth_m);
  const double s = frequency_spectrum(sea, omega) * cg;
  if (sea.model == SpectrumModel::kTma) return s * tma_depth_factor(omega, depth_m);
  const double ks = shoaling_coefficient(k, depth_m);
  return s * ks * ks;
}

double directional_spectrum(const SeaState& sea, double kx, double ky, double depth_m) {
  const double k = std::hypot(kx, ky);
  if (k <= 0.0) return 0.0;
  const double e = omnidirectional_spectrum(sea, k, depth_m);
  if (e == 0.0) return 0.0;
  const WindDirection w = wind_direction(sea);
  const double cos_theta = std::clamp((kx * w.x + ky * w.y) / k, -1.0, 1.0);
  const double sin_theta = (w.x * ky - w.y * kx) / k;
  return e * direction_factor(sea, cos_theta, std::atan2(sin_theta, cos_theta)) / k;
}

double band_variance(const SeaState& sea, double depth_m, double k_lo, double k_hi) {
  if (!(k_hi > k_lo) || k_lo <= 0.0 || sea.wind_speed_mps <= 0.0) return 0.0;
  // In u = ln k, which spreads the peak and the tail evenly; split at the peak wavenumber so
  // the first subdivision cannot step over it.
  auto integrand = [&](double u) {
    const double k = std::exp(u);
    return omnidirectional_spectrum(sea, k, depth_m) * k;
  };
  const double wp = peak_frequency(sea);
  const double kp = wp > 0.0 ? wavenumber(wp, depth_m) : 0.0;
  double total = 0.0, lo = std::log(k_lo);
  const double hi = std::log(k_hi);
  for (double split : {std::log(std::max(kp, 1e-300)) - 1.0, std::log(std::max(kp, 1e-300)) + 1.0}) {
    if (split > lo && split < hi) {
      total += zeroth_moment(integrand, lo, split, 1e-14);
      lo = split;
    }
  }
  return total + zeroth_moment(integrand, lo, hi, 1e-14);
}

}  // namespace littoral::ocean
