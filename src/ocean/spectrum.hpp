#pragma once
// Wind-sea spectra for the FFT ocean (Tessendorf 2001; Horvath 2015, "Empirical directional wave
// spectra for computer graphics", sec. 5): frequency spectra S(omega) in m^2 s/rad, a
// directional spreading D(theta) that integrates to 1, and Tessendorf's Phillips wavenumber
// spectrum. Plain C++; every spectrum is tested against its closed-form moments.
//  - Pierson-Moskowitz (fully developed sea, wind speed U at 19.5 m):
//      S = alpha g^2 w^-5 exp(-beta (w0 / w)^4), alpha = 8.1e-3, beta = 0.74, w0 = g / U,
//      so Hs = 4 sqrt(m0) = 2 sqrt(alpha / beta) U^2 / g = 0.209 U^2 / g, wp = w0 (4 beta / 5)^1/4;
//  - JONSWAP (fetch-limited, wind U at 10 m, fetch F): alpha = 0.076 (U^2 / (F g))^0.22,
//      wp = 22 (g^2 / (U F))^(1/3), peak enhancement gamma (3.3), sigma 0.07 / 0.09;
//  - TMA (finite depth): JONSWAP times Kitaigorodskii's depth factor, here in its exact form
//      Phi = w^5 / (2 g^2 k^3 c_g) from the dispersion relation (-> 1 in deep water,
//      -> (w sqrt(h/g))^2 / 2 in shallow water).

namespace littoral::ocean {

struct JonswapParameters {
  double wind_speed_mps = 10.0;   // at 10 m
  double fetch_m = 100'000.0;
  double gamma = 3.3;
};

double pierson_moskowitz(double omega, double wind_speed_mps);
double pierson_moskowitz_peak(double wind_speed_mps);            // rad/s
double pierson_moskowitz_hs(double wind_speed_mps);              // closed form, m

double jonswap(double omega, const JonswapParameters& p);
double jonswap_peak(const JonswapParameters& p);                 // rad/s
double jonswap_alpha(const JonswapParameters& p);

double tma_depth_factor(double omega, double depth_m);
double tma(double omega, const JonswapParameters& p, double depth_m);

// Spreading about the wind direction: D(theta) = N(s) cos^(2s)(theta / 2) (Longuet-Higgins),
// normalised over [-pi, pi] for any s > 0.
double spreading(double theta_rad, double s);

// Tessendorf's Phillips spectrum with small-wave suppression below `suppression_m`:
// P(k) = A exp(-1 / (k L)^2) / k^4 |k^ . w^|^2 exp(-k^2 l^2), L = U^2 / g.
double phillips(double kx, double ky, double wind_speed_mps, double wind_dir_x, double wind_dir_y,
                double amplitude, double suppression_m);

// Zeroth moment m0 = integral of S over omega in [lo, hi], by adaptive Simpson to `tolerance`.
template <class Spectrum>
double zeroth_moment(Spectrum&& s, double lo, double hi, double tolerance = 1e-10);

}  // namespace littoral::ocean

#include "ocean/detail/simpson.hpp"
