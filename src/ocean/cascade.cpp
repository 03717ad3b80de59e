#include "ocean/cascade.hpp"

#include "core/check.hpp"
#include "core/counter_rng.hpp"
#include "ocean/dispersion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace littoral::ocean {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPatchRatio = 7.31;
constexpr double kPeakWavelengthsPerPatch = 10.0;
constexpr std::uint64_t kAmplitudeStream = 0x6f6365616e2d6830ULL;  // "ocean-h0"

int signed_mode(int index, int n) { return index < n / 2 ? index : index - n; }

}  // namespace

std::vector<CascadeSpec> plan_cascades(const SeaState& sea, int n, int count, double first_patch_m) {
  LITTORAL_CHECK(n >= 4 && (n & (n - 1)) == 0, "cascade size a power of two >= 4");
  LITTORAL_CHECK(count >= 1, "at least one cascade");
  double patch = first_patch_m;
  if (patch <= 0.0) {
    const double lp = peak_wavelength(sea);
    patch = lp > 0.0 ? std::clamp(kPeakWavelengthsPerPatch * lp, 16.0, 20'000.0) : 100.0;
  }
  std::vector<CascadeSpec> specs;
  for (int i = 0; i < count; ++i) {
    CascadeSpec spec;
    spec.n = n;
    spec.patch_m = patch / std::pow(kPatchRatio, i);
    spec.k_lo = i == 0 ? 0.0 : specs.back().k_hi;
    const double nyquist = kPi * n / spec.patch_m;
    const double next_fundamental = 2.0 * kPi * kPatchRatio / spec.patch_m;
    spec.k_hi = i + 1 < count ? std::sqrt(nyquist * next_fundamental) : nyquist;
    specs.push_back(spec);
  }
  return specs;
}

WaveCascade::WaveCascade(const SeaState& sea, const CascadeSpec& spec, double depth_m,
                         std::uint64_t seed, int index, const CascadeOptions& options)
    : spec_(spec), depth_m_(depth_m), options_(options) {
  const int n = spec.n;
  LITTORAL_CHECK(n >= 4 && n % 2 == 0 && spec.patch_m > 0.0, "even cascade size and a patch > 0");
  LITTORAL_CHECK(depth_m > 0.0, "water depth > 0");
  const double dk = 2.0 * kPi / spec.patch_m;
  h0_.assign(static_cast<std::size_t>(n) * n, {0.0f, 0.0f});
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int mx = signed_mode(i, n), my = signed_mode(j, n);
      const double kx = mx * dk, ky = my * dk, k = std::hypot(kx, ky);
      if (k == 0.0 || k < spec.k_lo || k >= spec.k_hi) continue;
      const double f = directional_spectrum(sea, kx, ky, depth_m);
      if (!(f > 0.0)) continue;
      const RandomKey key{seed, kAmplitudeStream, static_cast<std::uint64_t>(index),
                          static_cast<std::uint64_t>(static_cast<std::int64_t>(mx)),
                          static_cast<std::uint64_t>(static_cast<std::int64_t>(my))};
      const auto [xi1, xi2] = random_normal_pair(key);
      const double a = 0.5 * std::sqrt(f) * dk * options.amplitude_scale;
      h0_[static_cast<std::size_t>(j) * n + i] = {static_cast<float>(xi1 * a),
                                                  static_cast<float>(xi2 * a)};
    }
  }
  // One angular frequency per distinct |k|^2 = (mx^2 + my^2) dk^2 of the half spectrum, those of
  // the modes within the band's largest mode number first (the only ones a band-limited
  // cascade turns each frame).
  const int half = n / 2 + 1, limit = max_mode();
  std::vector<std::int32_t> slot(static_cast<std::size_t>(2 * (n / 2) * (n / 2) + 1), -1);
  radius_index_.resize(static_cast<std::size_t>(n) * half);
  for (const bool in_band : {true, false}) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < half; ++i) {
        const int my = signed_mode(j, n);
        if ((i <= limit && std::abs(my) <= limit) != in_band) continue;
        const std::size_t r2 = static_cast<std::size_t>(i * i + my * my);
        if (slot[r2] < 0) {
          slot[r2] = static_cast<std::int32_t>(omega_.size());
          omega_.push_back(
              r2 == 0 ? 0.0 : angular_frequency(std::sqrt(static_cast<double>(r2)) * dk, depth_m));
        }
        radius_index_[static_cast<std::size_t>(j) * half + i] =
            static_cast<std::uint32_t>(slot[r2]);
      }
    }
    if (in_band) band_radii_ = omega_.size();
  }
  rotation_.resize(omega_.size());
  fields_ = std::make_unique<detail::InverseFftBatch>(n, field_count(), max_mode());
}

double WaveCascade::synthesized_variance() const {
  double sum = 0.0;
  for (const std::complex<float>& h : h0_) sum += 2.0 * std::norm(std::complex<double>(h));
  return sum;
}

std::vector<std::pair<double, double>> WaveCascade::mode_variances() const {
  const int n = spec_.n;
  const double dk = 2.0 * kPi / spec_.patch_m;
  std::vector<std::pair<double, double>> modes;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const std::complex<double> h = h0_[static_cast<std::size_t>(j) * n + i];
      if (h == 0.0) continue;
      modes.emplace_back(std::hypot(signed_mode(i, n), signed_mode(j, n)) * dk, 2.0 * std::norm(h));
    }
  }
  return modes;
}

void WaveCascade::scale_amplitudes(double factor) {
  for (std::complex<float>& h : h0_) h *= static_cast<float>(factor);
  evaluated_ = false;
}

void WaveCascade::phases(double t) {
  // The radii past the band's largest mode number are never read by a band-limited cascade.
  const std::size_t radii = max_mode() < spec_.n / 2 ? band_radii_ : omega_.size();
  for (std::size_t d = 0; d < radii; ++d) {
    // w t in double, wrapped to [-pi, pi] (error ~ 1e-16 w t: 1e-8 rad at t = 1e7 s), then the
    // sine in float.
    const double phase = omega_[d] * t;
    const float wrapped = static_cast<float>(phase - 2.0 * kPi * std::nearbyint(phase / (2.0 * kPi)));
    rotation_[d] = {std::cos(wrapped), -std::sin(wrapped)};
  }
}

// The spectra of every field (kFull) or of the three displacement derivatives only. Complex
// arithmetic written out: std::complex multiplication checks for infinities on every product.
template <bool kFull>
void WaveCascade::fill_spectra(detail::InverseFftBatch& batch) {
  const int n = spec_.n, half = n / 2 + 1;
  const float dk = static_cast<float>(2.0 * kPi / spec_.patch_m);
  const float lambda = static_cast<float>(options_.choppiness);
  const bool velocities = kFull && options_.velocities;
  const bool derivatives = !kFull || options_.derivatives;
  // out[f]: field f's plane; the Jacobian's own batch holds the three derivatives alone.
  float* out[kFieldCount] = {};
  for (int f = 0; f < kFieldCount; ++f) {
    const int p = kFull ? plane(static_cast<Field>(f)) : f - static_cast<int>(Field::kDxx);
    if (p >= 0 && p < batch.count()) out[f] = reinterpret_cast<float*>(batch.spectrum(p));
  }
  const float* h0 = reinterpret_cast<const float*>(h0_.data());
  const float* rotation = reinterpret_cast<const float*>(rotation_.data());
  auto put = [](float* plane, std::size_t e, float re, float im) {
    plane[2 * e] = re;
    plane[2 * e + 1] = im;
  };
  // Past the band's largest mode number the spectra are zero (batch.max_mode()).
  const int limit = batch.max_mode();
  for (int j = 0; j < n; ++j) {
    const int jn = (n - j) % n;
    const float ky = static_cast<float>(signed_mode(j, n)) * dk;
    const int columns = std::abs(signed_mode(j, n)) <= limit ? limit + 1 : 0;
    for (float* plane : out) {
      if (plane == nullptr) continue;
      const std::size_t row = static_cast<std::size_t>(j) * half;
      std::fill(plane + 2 * (row + columns), plane + 2 * (row + half), 0.0f);
    }
    for (int i = 0; i < columns; ++i) {
      const std::size_t e = static_cast<std::size_t>(j) * half + i;
      const std::size_t p = 2 * (static_cast<std::size_t>(j) * n + i);
      const std::size_t q = 2 * (static_cast<std::size_t>(jn) * n + (n - i) % n);
      const float kx = static_cast<float>(i) * dk;
      const float k = std::sqrt(kx * kx + ky * ky);
      const float c = rotation[2 * radius_index_[e]], s = rotation[2 * radius_index_[e] + 1];
      // a = h0(k) e^{-iwt}, b = conj(h0(-k) e^{-iwt}), h = a + b.
      const float ar = h0[p] * c - h0[p + 1] * s, ai = h0[p] * s + h0[p + 1] * c;
      const float br = h0[q] * c - h0[q + 1] * s, bi = -(h0[q] * s + h0[q + 1] * c);
      const float hr = ar + br, hi = ai + bi;
      const float ux = k > 0.0f ? kx / k : 0.0f, uy = k > 0.0f ? ky / k : 0.0f;
      if constexpr (kFull) {
        put(out[0], e, hr, hi);
        put(out[1], e, lambda * ux * hi, -lambda * ux * hr);  // -i lambda ux h
        put(out[2], e, lambda * uy * hi, -lambda * uy * hr);
        put(out[3], e, -kx * hi, kx * hr);                    // i kx h
        put(out[4], e, -ky * hi, ky * hr);
        if (derivatives) {
          put(out[5], e, lambda * kx * ux * hr, lambda * kx * ux * hi);
          put(out[6], e, lambda * ky * uy * hr, lambda * ky * uy * hi);
          put(out[7], e, lambda * kx * uy * hr, lambda * kx * uy * hi);
        }
        if (velocities) {
          const float omega = static_cast<float>(omega_[radius_index_[e]]);
          const float dr = omega * (ai - bi), di = -omega * (ar - br);  // -i w (a - b)
          put(out[8], e, ux * di, -ux * dr);                            // -i ux dh
          put(out[9], e, uy * di, -uy * dr);
          put(out[10], e, dr, di);
        }
      } else {
        put(out[5], e, lambda * kx * ux * hr, lambda * kx * ux * hi);
        put(out[6], e, lambda * ky * uy * hr, lambda * ky * uy * hi);
        put(out[7], e, lambda * kx * uy * hr, lambda * kx * uy * hi);
      }
    }
  }
}

void WaveCascade::evaluate(double t) {
  if (evaluated_ && t == time_) return;
  phases(t);
  fill_spectra<true>(*fields_);
  fields_->execute();
  time_ = t;
  evaluated_ = true;
}

// The largest |mode number| along either axis of a wavenumber below k_hi (all n / 2 for the
// last cascade, whose band ends at its Nyquist wavenumber).
int WaveCascade::max_mode() const {
  const double dk = 2.0 * kPi / spec_.patch_m;
  return static_cast<int>(std::min(std::ceil(spec_.k_hi / dk), spec_.n / 2.0));
}

int WaveCascade::field_count() const {
  return 5 + (options_.derivatives ? 3 : 0) + (options_.velocities ? 3 : 0);
}

int WaveCascade::plane(Field f) const {
  const int i = static_cast<int>(f);
  if (i < static_cast<int>(Field::kDxx)) return i;
  if (i < static_cast<int>(Field::kVelX)) return options_.derivatives ? i : -1;
  if (!options_.velocities) return -1;
  return options_.derivatives ? i : i - 3;
}

bool WaveCascade::has(Field f) const { return plane(f) >= 0; }

const float* WaveCascade::field(Field f) const {
  const int p = plane(f);
  LITTORAL_CHECK(evaluated_, "evaluate() before field()");
  LITTORAL_CHECK(p >= 0, "a field this cascade computes (velocities or derivatives off?)");
  return fields_->field(p);
}

void WaveCascade::jacobian(double t, std::vector<float>& out) {
  if (!jacobian_) jacobian_ = std::make_unique<detail::InverseFftBatch>(spec_.n, 3, max_mode());
  phases(t);
  fill_spectra<false>(*jacobian_);
  jacobian_->execute();
  const float* dxx = jacobian_->field(0);
  const float* dyy = jacobian_->field(1);
  const float* dxy = jacobian_->field(2);
  out.resize(jacobian_->spatial_size());
  for (std::size_t s = 0; s < out.size(); ++s) {
    out[s] = (1.0f + dxx[s]) * (1.0f + dyy[s]) - dxy[s] * dxy[s];
  }
}

}  // namespace littoral::ocean
