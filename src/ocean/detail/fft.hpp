#pragma once
// A batch of N x N complex-to-real inverse FFTs (FFTW, single precision) with its own aligned
// buffers. Planning is serialised (FFTW's planner is not thread-safe); execution is not, so each
// cascade runs its batch on its own thread. Plans use FFTW_ESTIMATE: the same plan every run, so
// the same input gives the same bytes (FFTW_MEASURE may pick a different algorithm each time).
// A band-limited batch (spectra zero wherever |mx| or |my| > max_mode) runs the inverse as its
// two passes by hand and skips the columns the limit leaves zero: the transforms along y of
// columns kx = 0 .. max_mode only, then the complex-to-real ones along x of every row. Every
// cascade but the last ends its band at sqrt(14.6 / N) of its Nyquist wavenumber (cascade.hpp;
// a quarter at N = 256), where this takes 0.6 of the whole 2-D transform's time; FFTW_ESTIMATE's
// 2-D plan splits into the same two passes, so the fields come out the same bytes.

#include <complex>
#include <cstddef>
#include <memory>

namespace littoral::ocean::detail {

class InverseFftBatch {
 public:
  // max_mode < 0 or >= n / 2: the whole 2-D transform.
  InverseFftBatch(int n, int count, int max_mode = -1);
  ~InverseFftBatch();
  InverseFftBatch(const InverseFftBatch&) = delete;
  InverseFftBatch& operator=(const InverseFftBatch&) = delete;

  int n() const { return n_; }
  int count() const { return count_; }
  int max_mode() const { return max_mode_; }
  std::size_t spectral_size() const { return static_cast<std::size_t>(n_) * (n_ / 2 + 1); }
  std::size_t spatial_size() const { return static_cast<std::size_t>(n_) * n_; }

  // Plane p of the half spectrum: rows ky (FFT order), columns kx = 0 .. n / 2.
  std::complex<float>* spectrum(int p);
  // Plane p of the real output, row-major (y rows of x), unnormalised: sum over k of F e^{ikx}.
  const float* field(int p) const;
  float* field(int p);

  void execute();  // destroys the spectra

 private:
  int n_ = 0, count_ = 0, max_mode_ = 0;
  std::complex<float>* spectra_ = nullptr;
  float* fields_ = nullptr;
  void* plan_ = nullptr;     // the 2-D transforms, or the row pass of a band-limited batch
  void* columns_ = nullptr;  // a band-limited batch's column pass
};

}  // namespace littoral::ocean::detail
