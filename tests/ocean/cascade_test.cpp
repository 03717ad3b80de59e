// FFT cascades against closed forms: realised significant height, single-mode phase speed,
// determinism and the time phase at 1e7 s.

#include "ocean/cascade.hpp"
#include "ocean/detail/fft.hpp"
#include "ocean/dispersion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <numbers>

namespace littoral::ocean {
namespace {

constexpr double kPi = std::numbers::pi;

double field_variance(const WaveCascade& c, Field f = Field::kHeight) {
  const float* v = c.field(f);
  const std::size_t count = static_cast<std::size_t>(c.spec().n) * c.spec().n;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t s = 0; s < count; ++s) sum += v[s], sum2 += double(v[s]) * v[s];
  const double mean = sum / double(count);
  return sum2 / double(count) - mean * mean;
}

// 4 sqrt(m0) of the realised height fields of 2 cascades of 256, averaged over seeds and times.
double realised_hs(const SeaState& sea, double depth) {
  const std::vector<CascadeSpec> specs = plan_cascades(sea, 256, 2);
  double variance = 0.0;
  int samples = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (double t : {0.0, 37.0}) {
      double v = 0.0;
      for (int c = 0; c < 2; ++c) {
        WaveCascade cascade(sea, specs[c], depth, seed, c, {1.0, false, 1.0});
        cascade.evaluate(t);
        v += field_variance(cascade);
      }
      variance += v;
      ++samples;
    }
  }
  return 4.0 * std::sqrt(variance / samples);
}

TEST(CascadeTest, RealisedSignificantHeightMatchesTheSpectrum) {
  struct Case {
    SpectrumModel model;
    double wind, depth;
  };
  for (const Case& c : {Case{SpectrumModel::kPiersonMoskowitz, 5.0, kDeep},
                        Case{SpectrumModel::kPiersonMoskowitz, 15.0, kDeep},
                        Case{SpectrumModel::kJonswap, 10.0, kDeep},
                        Case{SpectrumModel::kTma, 10.0, 8.0},
                        Case{SpectrumModel::kPhillips, 10.0, kDeep}}) {
    SeaState sea;
    sea.model = c.model;
    sea.wind_speed_mps = c.wind;
    const double expected = 4.0 * std::sqrt(band_variance(sea, c.depth, 1e-6, 1e3));
    const double hs = realised_hs(sea, c.depth);
    EXPECT_NEAR(hs, expected, 0.10 * expected) << to_string(c.model) << " U " << c.wind;
    if (c.model == SpectrumModel::kPiersonMoskowitz) {
      EXPECT_NEAR(hs, 0.209 * c.wind * c.wind / kGravity, 0.10 * hs);
    }
  }
}

TEST(CascadeTest, SynthesizedVarianceIsTheDiscretisedBandVariance) {
  SeaState sea;
  const CascadeSpec spec = plan_cascades(sea, 256, 1)[0];
  WaveCascade cascade(sea, spec, kDeep, 3, 0);
  const double continuous = band_variance(sea, kDeep, 2.0 * kPi / spec.patch_m, spec.k_hi);
  // One realisation: chi-square scatter of ~2^15 modes, mostly at the peak.
  EXPECT_NEAR(cascade.synthesized_variance(), continuous, 0.08 * continuous);
}

// One wave: the Phillips spectrum keeps only downwind modes, and (3, 0) is the only lattice
// point with |m| = 3 there, so the band 3 dk +- dk / 4 holds exactly one mode.
struct SingleMode {
  SeaState sea;
  CascadeSpec spec;
  double k = 0.0;
};

SingleMode single_mode() {
  SingleMode m;
  m.sea.model = SpectrumModel::kPhillips;
  m.sea.wind_from_deg = 270.0;  // towards +x
  m.sea.wind_speed_mps = 8.0;
  m.spec.n = 16;
  m.spec.patch_m = 60.0;
  const double dk = 2.0 * kPi / m.spec.patch_m;
  m.k = 3.0 * dk;
  m.spec.k_lo = m.k - 0.1 * dk;
  m.spec.k_hi = m.k + 0.1 * dk;
  return m;
}

// Complex amplitude of the mode (3, 0) in the height field: A = mean of eta e^{-ikx}.
std::complex<double> mode_amplitude(const WaveCascade& c, double k) {
  const int n = c.spec().n;
  const float* eta = c.field(Field::kHeight);
  std::complex<double> sum = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = i * c.spec().patch_m / n;
      sum += double(eta[j * n + i]) * std::exp(std::complex<double>(0.0, -k * x));
    }
  }
  return sum / double(n * n);
}

// A band-limited batch (its column pass over kx <= max_mode only, then the rows) gives the fields
// of the whole 2-D transform of the same spectra, here for three planes of 64^2 whose modes end
// at |m| = 9, with the largest ones on the limit itself.
TEST(CascadeTest, ABandLimitedBatchTransformsAsTheWhole2DOne) {
  const int n = 64, planes = 3, limit = 9;
  detail::InverseFftBatch whole(n, planes), limited(n, planes, limit);
  ASSERT_EQ(limited.max_mode(), limit);
  ASSERT_EQ(whole.max_mode(), n / 2);
  for (int p = 0; p < planes; ++p) {
    for (int j = 0; j < n; ++j) {
      const int my = j < n / 2 ? j : j - n;
      for (int i = 0; i <= n / 2; ++i) {
        const bool inside = i <= limit && std::abs(my) <= limit;
        const double x = i, y = j, z = p;
        const std::complex<float> v =
            inside ? std::complex<float>(static_cast<float>(std::sin(0.7 * x + 1.3 * y + z)),
                                         static_cast<float>(std::cos(0.4 * x - 0.9 * y)))
                   : 0.0f;
        const std::size_t e = static_cast<std::size_t>(j) * (n / 2 + 1) + i;
        whole.spectrum(p)[e] = limited.spectrum(p)[e] = v;
      }
    }
  }
  whole.execute();
  limited.execute();
  float largest = 0.0f, apart = 0.0f;
  for (int p = 0; p < planes; ++p) {
    for (std::size_t s = 0; s < whole.spatial_size(); ++s) {
      largest = std::max(largest, std::abs(whole.field(p)[s]));
      apart = std::max(apart, std::abs(whole.field(p)[s] - limited.field(p)[s]));
    }
  }
  EXPECT_GT(largest, 10.0f);
  EXPECT_LE(apart, 1e-6f * largest);  // measured on this VM's FFTW: the same bytes
}

TEST(CascadeTest, SingleModeTravelsDownwindAtThePhaseSpeed) {
  const SingleMode m = single_mode();
  for (double depth : {kDeep, 2.0}) {
    WaveCascade cascade(m.sea, m.spec, depth, 11, 0);
    int modes = 0;  // (0, +-3) get cos(90 deg) ~ 1e-17 of the energy: not a mode
    for (const auto& [k, variance] : cascade.mode_variances()) modes += variance > 1e-12 * cascade.synthesized_variance();
    EXPECT_EQ(modes, 1);
    // The phase of e^{i(kx - wt)} falls by w dt per step; unwrap over a period.
    const double omega = angular_frequency(m.k, depth);
    const double dt = 0.1 * 2.0 * kPi / omega / 8.0;
    cascade.evaluate(0.0);
    double phase = std::arg(mode_amplitude(cascade, m.k)), start = phase;
    for (int step = 1; step <= 80; ++step) {
      cascade.evaluate(step * dt);
      const double next = std::arg(mode_amplitude(cascade, m.k));
      phase += std::remainder(next - phase, 2.0 * kPi);
    }
    const double measured_speed = -(phase - start) / (80 * dt) / m.k;
    EXPECT_NEAR(measured_speed, phase_speed(m.k, depth), 0.01 * phase_speed(m.k, depth))
        << "depth " << depth;
    EXPECT_GT(measured_speed, 0.0) << "crests move along +x";
  }
}

// Complex amplitude of mode (3, 0) in any field.
std::complex<double> mode_amplitude(const WaveCascade& c, Field f, double k) {
  const int n = c.spec().n;
  const float* v = c.field(f);
  std::complex<double> sum = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      sum += double(v[j * n + i]) * std::exp(std::complex<double>(0.0, -k * i * c.spec().patch_m / n));
    }
  }
  return sum / double(n * n);
}

TEST(CascadeTest, DerivedFieldsOfOneModeFollowFromItsHeight) {
  const SingleMode m = single_mode();
  const double lambda = 0.7, depth = 3.0;
  WaveCascade c(m.sea, m.spec, depth, 4, 0, {lambda, true, 1.0});
  c.evaluate(1.3);
  const std::complex<double> a = mode_amplitude(c, Field::kHeight, m.k), i(0.0, 1.0);
  const double omega = angular_frequency(m.k, depth), tol = 1e-5 * std::abs(a);
  // eta = A e^{i(kx - wt)}, the wave along +x: D = -i lambda A, slope = i k A,
  // dDx/dx = lambda k A, velocity: d eta/dt = -i w A, u = -i (-i w A) = -w A.
  EXPECT_LT(std::abs(mode_amplitude(c, Field::kDispX, m.k) - (-i * lambda * a)), tol);
  EXPECT_LT(std::abs(mode_amplitude(c, Field::kSlopeX, m.k) - i * m.k * a), tol * m.k);
  EXPECT_LT(std::abs(mode_amplitude(c, Field::kDxx, m.k) - lambda * m.k * a), tol * m.k);
  EXPECT_LT(std::abs(mode_amplitude(c, Field::kVelZ, m.k) - (-i * omega * a)), tol * omega);
  EXPECT_LT(std::abs(mode_amplitude(c, Field::kVelX, m.k) - (-omega * a)), tol * omega);
  for (Field f : {Field::kDispY, Field::kSlopeY, Field::kDyy, Field::kDxy, Field::kVelY}) {
    EXPECT_LT(std::abs(mode_amplitude(c, f, m.k)), tol * 10.0) << "field " << int(f);
  }
}

TEST(CascadeTest, TimePhaseIsExactAtTenMillionSeconds) {
  const SingleMode m = single_mode();
  WaveCascade cascade(m.sea, m.spec, kDeep, 11, 0);
  cascade.evaluate(0.0);
  const std::complex<double> a0 = mode_amplitude(cascade, m.k);
  const double omega = angular_frequency(m.k, kDeep);
  for (double t : {1e7, 1e7 + 1.0 / 30.0}) {
    cascade.evaluate(t);
    const std::complex<double> a = mode_amplitude(cascade, m.k);
    // Reference phase in long double.
    const long double phase = std::fmod(static_cast<long double>(omega) * t, 2.0L * kPi);
    const std::complex<double> expected =
        a0 * std::exp(std::complex<double>(0.0, -static_cast<double>(phase)));
    EXPECT_LT(std::abs(a - expected), 1e-5 * std::abs(a0)) << "t " << t;
  }
}

TEST(CascadeTest, SameSeedSameBytesAndEvaluationOrderDoesNotMatter) {
  SeaState sea;
  const CascadeSpec spec = plan_cascades(sea, 64, 2)[1];
  WaveCascade a(sea, spec, 12.0, 5, 1), b(sea, spec, 12.0, 5, 1), c(sea, spec, 12.0, 6, 1);
  a.evaluate(3.0);
  b.evaluate(100.0);
  b.evaluate(3.0);
  c.evaluate(3.0);
  const std::size_t bytes = 64 * 64 * sizeof(float);
  for (int f = 0; f < kFieldCount; ++f) {
    EXPECT_EQ(std::memcmp(a.field(Field(f)), b.field(Field(f)), bytes), 0) << "field " << f;
  }
  EXPECT_NE(std::memcmp(a.field(Field::kHeight), c.field(Field::kHeight), bytes), 0);
}

TEST(CascadeTest, VelocityFieldsAreTheTimeDerivatives) {
  SeaState sea;
  const CascadeSpec spec = plan_cascades(sea, 64, 1)[0];
  WaveCascade c(sea, spec, kDeep, 2, 0, {0.8, true, 1.0});
  const double t = 4.0, dt = 1e-3;
  c.evaluate(t + dt);
  const std::vector<float> up(c.field(Field::kHeight), c.field(Field::kHeight) + 64 * 64);
  const std::vector<float> dx_up(c.field(Field::kDispX), c.field(Field::kDispX) + 64 * 64);
  c.evaluate(t - dt);
  const std::vector<float> down(c.field(Field::kHeight), c.field(Field::kHeight) + 64 * 64);
  const std::vector<float> dx_down(c.field(Field::kDispX), c.field(Field::kDispX) + 64 * 64);
  c.evaluate(t);
  double err = 0.0, scale = 0.0, err_x = 0.0, scale_x = 0.0;
  for (int s = 0; s < 64 * 64; ++s) {
    const double fd = (up[s] - down[s]) / (2.0 * dt);
    err = std::max(err, std::abs(fd - c.field(Field::kVelZ)[s]));
    scale = std::max(scale, std::abs(fd));
    // Horizontal orbital velocity is d D / dt without lambda.
    const double fdx = (dx_up[s] - dx_down[s]) / (2.0 * dt) / 0.8;
    err_x = std::max(err_x, std::abs(fdx - c.field(Field::kVelX)[s]));
    scale_x = std::max(scale_x, std::abs(fdx));
  }
  EXPECT_LT(err, 2e-3 * scale);
  EXPECT_LT(err_x, 2e-3 * scale_x);
}

}  // namespace
}  // namespace littoral::ocean
