#pragma once
// The sea state as a wavenumber spectrum: one of the frequency spectra of spectrum.hpp (or
// Tessendorf's Phillips spectrum) turned into the directional wavenumber spectrum F(kx, ky) that
// the FFT cascades sample (Tessendorf 2001 sec. 3.3; Horvath 2015 sec. 4-5), at a water depth.
//   F(kx, ky) = E(k) D(theta) / k,  E(k) = S(omega(k)) c_g(k) Ks(k)^2,  integral of F = m0,
// with theta measured from the direction the wind blows towards, and Ks the linear shoaling
// coefficient sqrt(c_g,deep / c_g(h)) (energy flux conservation; 1 in deep water). The TMA model
// carries its own depth factor instead of Ks. Plain C++.

#include <string_view>

namespace littoral::ocean {

enum class SpectrumModel { kPhillips, kPiersonMoskowitz, kJonswap, kTma };
std::string_view to_string(SpectrumModel model);

struct SeaState {
  SpectrumModel model = SpectrumModel::kJonswap;
  double wind_speed_mps = 10.0;   // 10 m (19.5 m for Pierson-Moskowitz); 0 = flat sea
  double wind_from_deg = 270.0;   // meteorological: where the wind comes from, clockwise from north
  double fetch_m = 100'000.0;     // JONSWAP, TMA
  double gamma = 3.3;             // JONSWAP, TMA peak enhancement
  double spreading_s = 8.0;       // cos^(2s)(theta / 2) spreading (frequency spectra)
  double phillips_amplitude = 1e-3;      // Phillips A (dimensionless: F = A e^(-1/(kL)^2) / k^4 ...)
  double phillips_suppression_m = 0.05;  // Phillips small-wave suppression length l
};

// Unit vector (east, north) the wind blows towards.
struct WindDirection {
  double x = 0.0, y = 0.0;
};
WindDirection wind_direction(const SeaState& sea);

// Peak angular frequency (rad/s) of the frequency spectrum (Phillips: that of the Pierson-
// Moskowitz spectrum of the same wind); 0 for a flat sea.
double peak_frequency(const SeaState& sea);
// Peak wavelength (m) in deep water, 2 pi g / omega_p^2; 0 for a flat sea.
double peak_wavelength(const SeaState& sea);

double shoaling_coefficient(double k, double depth_m);

// Omnidirectional wavenumber spectrum E(k) (m^3): m0 = integral of E dk over (0, inf).
double omnidirectional_spectrum(const SeaState& sea, double k, double depth_m);
// Directional wavenumber spectrum F(kx, ky) (m^4): m0 = integral of F over the plane.
double directional_spectrum(const SeaState& sea, double kx, double ky, double depth_m);
// m0 (m^2) of the wavenumbers with k_lo <= |k| < k_hi, by adaptive quadrature.
double band_variance(const SeaState& sea, double depth_m, double k_lo, double k_hi);

}  // namespace littoral::ocean
