#include "ocean/detail/fft.hpp"

#include "core/check.hpp"

#include <fftw3.h>

#include <mutex>

namespace littoral::ocean::detail {
namespace {

std::mutex& planner_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

InverseFftBatch::InverseFftBatch(int n, int count) : n_(n), count_(count) {
  LITTORAL_CHECK(n >= 2 && n % 2 == 0 && count >= 1, "even FFT size >= 2 and at least one plane");
  spectra_ = reinterpret_cast<std::complex<float>*>(
      fftwf_alloc_complex(spectral_size() * static_cast<std::size_t>(count)));
  fields_ = fftwf_alloc_real(spatial_size() * static_cast<std::size_t>(count));
  if (spectra_ != nullptr && fields_ != nullptr) {
    const int dims[2] = {n, n};
    const std::lock_guard lock(planner_mutex());
    plan_ = fftwf_plan_many_dft_c2r(2, dims, count, reinterpret_cast<fftwf_complex*>(spectra_),
                                    nullptr, 1, static_cast<int>(spectral_size()), fields_, nullptr,
                                    1, static_cast<int>(spatial_size()), FFTW_ESTIMATE);
  }
  if (plan_ == nullptr) {
    fftwf_free(spectra_);
    fftwf_free(fields_);
    LITTORAL_CHECK(false, "FFT buffers allocated and FFTW plan created");
  }
}

InverseFftBatch::~InverseFftBatch() {
  {
    const std::lock_guard lock(planner_mutex());
    fftwf_destroy_plan(static_cast<fftwf_plan>(plan_));
  }
  fftwf_free(spectra_);
  fftwf_free(fields_);
}

std::complex<float>* InverseFftBatch::spectrum(int p) {
  return spectra_ + spectral_size() * static_cast<std::size_t>(p);
}

const float* InverseFftBatch::field(int p) const {
  return fields_ + spatial_size() * static_cast<std::size_t>(p);
}

float* InverseFftBatch::field(int p) {
  return fields_ + spatial_size() * static_cast<std::size_t>(p);
}

void InverseFftBatch::execute() { fftwf_execute(static_cast<fftwf_plan>(plan_)); }

}  // namespace littoral::ocean::detail
