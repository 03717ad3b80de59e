#pragma once
// Blackbody radiance (Planck's law) per wavelength and integrated over a spectral band, for the
// IR and laser-band radiometry of every pass. The band integral uses the exponential series of
// Widger & Woodall (1976, Bull. Am. Meteorol. Soc. 57, 1217) for x = c2 / (lambda T) >= 2 and
// the Bernoulli (small-x) series of the complement below, so it is exact to ~1e-12 relative,
// costs a few dozen operations, and stays finite from 1 K to 6000 K and beyond: a radiance too
// small for a double is 0, never NaN or inf. CODATA 2018 constants. Plain C++.

#include <array>

namespace littoral::radiometry {

inline constexpr double kPlanck = 6.62607015e-34;      // J s
inline constexpr double kLightSpeed = 299792458.0;     // m/s
inline constexpr double kBoltzmann = 1.380649e-23;     // J/K
inline constexpr double kC1L = 2.0 * kPlanck * kLightSpeed * kLightSpeed;    // W m^2 / sr
inline constexpr double kC2 = kPlanck * kLightSpeed / kBoltzmann;            // m K
inline constexpr double kStefanBoltzmann = 5.670374419e-8;                   // W m^-2 K^-4

// Spectral radiance L_lambda (W m^-2 sr^-1 per metre of wavelength).
double spectral_radiance(double wavelength_m, double temperature_k);

// Radiance (W m^-2 sr^-1) between two wavelengths, lo < hi (metres; hi may be infinity).
double band_radiance(double lo_m, double hi_m, double temperature_k);

// The temperature whose band radiance is `radiance` (inverse of band_radiance, by Newton on
// log radiance): the brightness temperature of an IR measurement.
double brightness_temperature(double lo_m, double hi_m, double radiance);

// How the passes vary a class's band radiance across its region, B(T + c v) for v in [-1, 1]:
// the quartic through its values at the five nodes v = -1, -1/2, 0, 1/2, 1, evaluated at v.
double quartic_through_nodes(const std::array<double, 5>& values, double v);

}  // namespace littoral::radiometry
