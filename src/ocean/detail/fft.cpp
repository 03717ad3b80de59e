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

InverseFftBatch::InverseFftBatch(int n, int count, int max_mode)
    : n_(n), count_(count), max_mode_(max_mode < 0 || max_mode >= n / 2 ? n / 2 : max_mode) {
  LITTORAL_CHECK(n >= 2 && n % 2 == 0 && count >= 1, "even FFT size >= 2 and at least one plane");
  spectra_ = reinterpret_cast<std::complex<float>*>(
      fftwf_alloc_complex(spectral_size() * static_cast<std::size_t>(count)));
  fields_ = fftwf_alloc_real(spatial_size() * static_cast<std::size_t>(count));
  if (spectra_ != nullptr && fields_ != nullptr) {
    auto* spectra = reinterpret_cast<fftwf_complex*>(spectra_);
    const int half = n / 2 + 1, planes = static_cast<int>(spectral_size());
    const std::lock_guard lock(planner_mutex());
    if (max_mode_ == n / 2) {
      const int dims[2] = {n, n};
      plan_ = fftwf_plan_many_dft_c2r(2, dims, count, spectra, nullptr, 1, planes, fields_, nullptr,
                                      1, static_cast<int>(spatial_size()), FFTW_ESTIMATE);
    } else {
      // Along y (stride: a row of the half spectrum), in place, for kx = 0 .. max_mode of every
      // plane; then along x, each row of each plane into its real row.
      const fftwf_iodim column{n, half, half};
      const fftwf_iodim columns[2] = {{max_mode_ + 1, 1, 1}, {count, planes, planes}};
      columns_ = fftwf_plan_guru_dft(1, &column, 2, columns, spectra, spectra, FFTW_BACKWARD,
                                     FFTW_ESTIMATE);
      const fftwf_iodim row{n, 1, 1};
      const fftwf_iodim rows[2] = {{n, half, n}, {count, planes, static_cast<int>(spatial_size())}};
      plan_ = columns_ == nullptr
                  ? nullptr
                  : fftwf_plan_guru_dft_c2r(1, &row, 2, rows, spectra, fields_, FFTW_ESTIMATE);
    }
  }
  if (plan_ == nullptr) {
    if (columns_ != nullptr) {
      const std::lock_guard lock(planner_mutex());
      fftwf_destroy_plan(static_cast<fftwf_plan>(columns_));
    }
    fftwf_free(spectra_);
    fftwf_free(fields_);
    LITTORAL_CHECK(false, "FFT buffers allocated and FFTW plan created");
  }
}

InverseFftBatch::~InverseFftBatch() {
  {
    const std::lock_guard lock(planner_mutex());
    fftwf_destroy_plan(static_cast<fftwf_plan>(plan_));
    if (columns_ != nullptr) fftwf_destroy_plan(static_cast<fftwf_plan>(columns_));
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

void InverseFftBatch::execute() {
  if (columns_ != nullptr) fftwf_execute(static_cast<fftwf_plan>(columns_));
  fftwf_execute(static_cast<fftwf_plan>(plan_));
}

}  // namespace littoral::ocean::detail
