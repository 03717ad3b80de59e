#pragma once
// A batch of N x N complex-to-real inverse FFTs (FFTW, single precision) with its own aligned
// buffers. Planning is serialised (FFTW's planner is not thread-safe); execution is not, so each
// cascade runs its batch on its own thread. Plans use FFTW_ESTIMATE: the same plan every run, so
// the same input gives the same bytes (FFTW_MEASURE may pick a different algorithm each time).

#include <complex>
#include <cstddef>
#include <memory>

namespace littoral::ocean::detail {

class InverseFftBatch {
 public:
  InverseFftBatch(int n, int count);
  ~InverseFftBatch();
  InverseFftBatch(const InverseFftBatch&) = delete;
  InverseFftBatch& operator=(const InverseFftBatch&) = delete;

  int n() const { return n_; }
  int count() const { return count_; }
  std::size_t spectral_size() const { return static_cast<std::size_t>(n_) * (n_ / 2 + 1); }
  std::size_t spatial_size() const { return static_cast<std::size_t>(n_) * n_; }

  // Plane p of the half spectrum: rows ky (FFT order), columns kx = 0 .. n / 2.
  std::complex<float>* spectrum(int p);
  // Plane p of the real output, row-major (y rows of x), unnormalised: sum over k of F e^{ikx}.
  const float* field(int p) const;
  float* field(int p);

  void execute();  // destroys the spectra

 private:
  int n_ = 0, count_ = 0;
  std::complex<float>* spectra_ = nullptr;
  float* fields_ = nullptr;
  void* plan_ = nullptr;
};

}  // namespace littoral::ocean::detail
