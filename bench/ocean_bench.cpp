// Error against run time of the FFT ocean (docs/design.md, "Ocean"). For N in {64 .. 1024} and 1 to
// 3 cascades of a JONSWAP sea (U10 = 10 m/s, fetch 100 km, deep water, choppiness 1, velocities
// on), per frame:
//   work_ms   the cascades' evaluation on one thread (spectrum evolution + FFTs), median;
//   bare_ms   the same number of bare FFTW c2r transforms of the same size, one thread, median
//             (whole 2-D ones: a band-limited cascade skips the columns its band leaves zero,
//             ocean/detail/fft.hpp, so its work can be under its bare transforms);
//   update_ms OceanSurface::update() on all hardware threads, foam included, median and p99;
// with the three velocity fields (physics) and without them (a scene with no boats), and the
// error against the continuous spectrum:
//   hs_bias         (Hs of the realised height fields, variance averaged over 16 seeds)
//                   / 4 sqrt(m0)
//                   - 1: what the discretisation (patch, N, band edges) loses or adds;
//   hs_scatter      the standard deviation over seeds of one realisation's Hs / 4 sqrt(m0);
// The last rows vary the first patch size (5, 20, 40 peak wavelengths against the default 10) at
// N = 256 with 2 cascades, then a coastal sea's update (N = 256, 2 cascades and the default depth
// bands 20, 6 and 2 m, no velocities) with the bands' derivatives (a sea boats query) and
// without them (a sea only drawn): columns `bands` and `band_derivatives`. Columns:
//   spectrum_error  sum over log-k bins (10 a decade, 0.25 kp .. 100 kp) of |E - E_continuous| /
//                   sum of E_continuous, E the expected discrete spectrum sum F dk^2 (no seed
//                   scatter), and spectrum_error_16 the same for the realised spectrum averaged
//                   over the 16 seeds.
// CSV on stdout. Run through scripts/bench-ocean.sh.

#include "ocean/cascade.hpp"
#include "ocean/detail/fft.hpp"
#include "ocean/ocean_surface.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <numbers>
#include <thread>
#include <vector>

namespace littoral::ocean {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

struct Errors {
  double hs_bias = 0.0, hs_scatter = 0.0, spectrum = 0.0, spectrum_realised = 0.0;
};

double height_variance(const WaveCascade& cascade) {
  const float* eta = cascade.field(Field::kHeight);
  const std::size_t count = static_cast<std::size_t>(cascade.spec().n) * cascade.spec().n;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t s = 0; s < count; ++s) sum += eta[s], sum2 += double{eta[s]} * eta[s];
  return sum2 / double(count) - std::pow(sum / double(count), 2);
}

Errors errors(const OceanConfig& base) {
  const SeaState& sea = base.sea;
  const double kp = std::pow(peak_frequency(sea), 2) / kGravity;
  const double k_lo = 0.25 * kp, k_hi = 100.0 * kp;
  const int bins = static_cast<int>(std::round(10.0 * std::log10(k_hi / k_lo)));
  auto bin_of = [&](double k) { return static_cast<int>(std::floor(10.0 * std::log10(k / k_lo))); };
  std::vector<double> realised(bins, 0.0), expected(bins, 0.0);
  const double hs_continuous = 4.0 * std::sqrt(band_variance(sea, kDeep, 1e-6, 1e3));
  const int seeds = 16;
  double variance_sum = 0.0, hs_sum = 0.0, hs_sum2 = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    OceanConfig config = base;
    config.seed = static_cast<std::uint64_t>(seed);
    config.foam = false;
    config.velocities = false;
    OceanSurface surface(config);
    surface.update(0.0);
    double variance = 0.0;
    for (int c = 0; c < config.cascades; ++c) {
      const WaveCascade& cascade = surface.cascade(0, c);
      variance += height_variance(cascade);
      for (const auto& [k, v] : cascade.mode_variances()) {
        const int b = bin_of(k);
        if (b >= 0 && b < bins) realised[b] += v / seeds;
      }
    }
    variance_sum += variance;
    const double hs = 4.0 * std::sqrt(variance) / hs_continuous;
    hs_sum += hs, hs_sum2 += hs * hs;
  }
  // The expected discrete spectrum: F dk^2 at every grid wavenumber of each cascade's band.
  for (const CascadeSpec& spec : plan_cascades(sea, base.n, base.cascades, base.first_patch_m)) {
    const double dk = 2.0 * std::numbers::pi / spec.patch_m;
    for (int my = -spec.n / 2; my < spec.n / 2; ++my) {
      for (int mx = -spec.n / 2; mx < spec.n / 2; ++mx) {
        const double k = std::hypot(mx, my) * dk;
        const int b = k > 0.0 ? bin_of(k) : -1;
        if (k < spec.k_lo || k >= spec.k_hi || b < 0 || b >= bins) continue;
        expected[b] += directional_spectrum(sea, mx * dk, my * dk, kDeep) * dk * dk;
      }
    }
  }
  double diff = 0.0, diff_realised = 0.0, total = 0.0;
  for (int b = 0; b < bins; ++b) {
    const double lo = k_lo * std::pow(10.0, b / 10.0), hi = k_lo * std::pow(10.0, (b + 1) / 10.0);
    const double continuous = band_variance(sea, kDeep, lo, hi);
    diff += std::abs(expected[b] - continuous);
    diff_realised += std::abs(realised[b] - continuous);
    total += continuous;
  }
  Errors e;
  e.hs_bias = 4.0 * std::sqrt(variance_sum / seeds) / hs_continuous - 1.0;
  e.hs_scatter = std::sqrt(std::max(0.0, hs_sum2 / seeds - std::pow(hs_sum / seeds, 2)));
  e.spectrum = diff / total;
  e.spectrum_realised = diff_realised / total;
  return e;
}

void run(int n, int cascades, bool velocities, double patch_over_peak = 0.0,
         const std::vector<double>& bands = {}, bool band_derivatives = true) {
  OceanConfig config;
  config.n = n;
  config.cascades = cascades;
  config.seed = 1;
  config.velocities = velocities;
  config.first_patch_m = patch_over_peak * peak_wavelength(config.sea);
  config.depth_bands_m = bands;
  config.band_derivatives = band_derivatives;
  OceanSurface surface(config);
  const int frames = n >= 1024 ? 12 : 40;
  const double dt = 1.0 / 30.0;
  surface.update(0.0);  // warm-up (and the foam history)
  std::vector<double> work, update, bare;
  for (int f = 1; f <= frames; ++f) {
    const double t = f * dt;
    auto start = Clock::now();
    for (int c = 0; c < cascades; ++c) surface.cascade(0, c).evaluate(t + 1000.0);
    work.push_back(ms_since(start));
    start = Clock::now();
    surface.update(t);
    update.push_back(ms_since(start));
  }
  const int transforms = surface.transforms_per_update();
  detail::InverseFftBatch batch(n, surface.cascade(0, 0).field_count());
  for (int f = 0; f <= frames; ++f) {
    for (int p = 0; p < batch.count(); ++p) {
      std::fill_n(batch.spectrum(p), batch.spectral_size(), std::complex<float>(0.5f, 0.25f));
    }
    const auto start = Clock::now();
    for (int c = 0; c < cascades; ++c) batch.execute();
    if (f > 0) bare.push_back(ms_since(start));
  }
  const Errors e = errors(config);
  const double w = percentile(work, 0.5), b = percentile(bare, 0.5);
  std::printf("%d,%d,%d,%.1f,%d,%.4f,%.4f,%.3f,%.4f,%.4f,%.5f,%.5f,%.5f,%.5f,%zu,%d\n", n, cascades,
              velocities ? 1 : 0, surface.specs()[0].patch_m, transforms, w, b, w / b,
              percentile(update, 0.5), percentile(update, 0.99), e.hs_bias, e.hs_scatter,
              e.spectrum, e.spectrum_realised, bands.size(), band_derivatives ? 1 : 0);
  std::fflush(stdout);
}

}  // namespace
}  // namespace littoral::ocean

int main(int argc, char** argv) {
  const int only_n = argc > 1 ? std::atoi(argv[1]) : 0;  // a single N, for quick checks
  std::printf("# JONSWAP U10 10 m/s, fetch 100 km, deep; %u hardware threads\n",
              std::thread::hardware_concurrency());
  std::printf(
      "n,cascades,velocities,patch_m,transforms,work_ms,bare_ms,work_over_bare,update_ms,"
      "update_p99_ms,hs_bias,hs_scatter,spectrum_error,spectrum_error_16,bands,"
      "band_derivatives\n");
  for (bool velocities : {true, false}) {
    for (int n : {64, 128, 256, 512, 1024}) {
      if (only_n != 0 && n != only_n) continue;
      for (int cascades = 1; cascades <= 3; ++cascades) littoral::ocean::run(n, cascades, velocities);
    }
  }
  // The first patch against the peak wavelength (default 10): coarser wavenumber sampling of
  // the peak against more of the spectrum's high end, at N = 256 with 2 cascades.
  if (only_n == 0 || only_n == 256) {
    for (double patch : {5.0, 20.0, 40.0}) littoral::ocean::run(256, 2, false, patch);
    for (bool derivatives : {true, false})
      littoral::ocean::run(256, 2, false, 0.0, {20.0, 6.0, 2.0}, derivatives);
  }
}
