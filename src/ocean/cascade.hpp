#pragma once
// One FFT wave cascade (Tessendorf 2001 sec. 3.3-3.4): an N x N realisation, on a periodic
// patch of side L, of the wavenumbers k_lo <= |k| < k_hi of a sea state at one water depth,
// evolved in time by the dispersion relation and transformed into height, choppy horizontal
// displacement (scaled by lambda), slopes, the displacement's derivatives (for the Jacobian
// that drives foam) and the water's orbital velocity at the surface.
//   h(k, t) = h0(k) e^{-i w t} + conj(h0(-k)) e^{+i w t},   h0 = (xi_1 + i xi_2) sqrt(F) dk / 2,
// so that each component travels along +k (Tessendorf's e^{+iwt} runs it along -k, which only
// a symmetric spectrum hides) and the time-mean variance is sum F dk^2 = m0 of the band.
// xi are counter-based normals keyed by (seed, cascade, mode numbers): the same seed gives the
// same bytes, whatever the thread count. The phase w t is formed in double and wrapped before
// its sine is taken, so the surface is as smooth at t = 1e7 s as at t = 0.

#include "ocean/detail/fft.hpp"
#include "ocean/sea_state.hpp"

#include <complex>
#include <cstdint>
#include <memory>
#include <vector>

namespace littoral::ocean {

struct CascadeSpec {
  int n = 256;            // samples a side, even
  double patch_m = 0.0;   // side of the periodic patch
  double k_lo = 0.0;      // rad/m, inclusive
  double k_hi = 0.0;      // rad/m, exclusive; at most the Nyquist wavenumber pi n / L
};

// `count` cascades of n samples: the first patch is `first_patch_m` (0: ten peak wavelengths),
// each next one 7.31 times smaller (a ratio that is no simple fraction, so the patches never
// tile in step); band edges at the geometric mean of the next patch's fundamental and this
// patch's Nyquist wavenumber, the last band ending at its Nyquist wavenumber.
std::vector<CascadeSpec> plan_cascades(const SeaState& sea, int n, int count,
                                       double first_patch_m = 0.0);

enum class Field : int {
  kHeight, kDispX, kDispY,      // m; displacements already times lambda
  kSlopeX, kSlopeY,             // d height / dx, dy
  kDxx, kDyy, kDxy,             // d DispX / dx, d DispY / dy, d DispX / dy (= d DispY / dx)
  kVelX, kVelY, kVelZ,          // orbital velocity of the water at the surface, m/s (no lambda)
};
inline constexpr int kRenderFieldCount = 8;
inline constexpr int kFieldCount = 11;

struct CascadeOptions {
  double choppiness = 1.0;     // lambda
  bool velocities = true;      // also the three velocity fields (physics needs them)
  double amplitude_scale = 1.0;
  // Also Dxx, Dyy, Dxy (the choppy map's Jacobian: whitecap foam, and the physics query's
  // inversion and normal); a cascade only drawn needs height, displacement and slopes.
  bool derivatives = true;
};

class WaveCascade {
 public:
  WaveCascade(const SeaState& sea, const CascadeSpec& spec, double depth_m, std::uint64_t seed,
              int index, const CascadeOptions& options = {});

  const CascadeSpec& spec() const { return spec_; }
  double depth_m() const { return depth_m_; }
  double choppiness() const { return options_.choppiness; }
  // The transforms evaluate() runs: 5 fields, 3 more with derivatives, 3 more with velocities.
  int field_count() const;
  bool has(Field f) const;

  // Time mean of the height variance, sum over k of 2 |h0|^2 (m^2).
  double synthesized_variance() const;
  // (|k|, 2 |h0(k)|^2) of every mode, for spectrum checks.
  std::vector<std::pair<double, double>> mode_variances() const;
  void scale_amplitudes(double factor);

  // Every field at time t (s); fields are N x N, row-major, rows of y, sample (i, j) at
  // (i L / N, j L / N) of the patch.
  void evaluate(double t);
  double time() const { return time_; }
  const float* field(Field f) const;  // a field the options asked for (has(f))
  // The Jacobian determinant (1 + Dxx)(1 + Dyy) - Dxy^2 of the choppy map at time t, N x N,
  // computed in its own buffers (evaluate()'s fields are left as they are).
  void jacobian(double t, std::vector<float>& out);

 private:
  void phases(double t);
  int plane(Field f) const;  // of fields_, -1 when not computed
  int max_mode() const;
  template <bool kFull>
  void fill_spectra(detail::InverseFftBatch& batch);

  CascadeSpec spec_;
  double depth_m_;
  CascadeOptions options_;
  std::vector<std::complex<float>> h0_;           // N x N, FFT order
  std::vector<std::uint32_t> radius_index_;       // per half-spectrum entry: distinct |k|
  std::vector<double> omega_;                     // per distinct |k|, those within max_mode() first
  std::size_t band_radii_ = 0;                    // how many of them lie within max_mode()
  std::vector<std::complex<float>> rotation_;     // e^{-i w t} per distinct |k|
  std::unique_ptr<detail::InverseFftBatch> fields_, jacobian_;
  double time_ = 0.0;
  bool evaluated_ = false;
};

}  // namespace littoral::ocean
