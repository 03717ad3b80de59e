#pragma once
// Adaptive Simpson quadrature (Lyness 1969, with Richardson's correction): the reference
// integrator of the spectral and radiometric tests and of the few integrals the models need.

#include <cmath>

namespace littoral {
namespace detail {

template <class F>
double simpson_step(F& f, double a, double b, double fa, double fm, double fb, double whole,
                    double tolerance, int depth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) <= 15.0 * tolerance) {
    return left + right + (left + right - whole) / 15.0;
  }
  return simpson_step(f, a, m, fa, flm, fm, left, tolerance / 2, depth - 1) +
         simpson_step(f, m, b, fm, frm, fb, right, tolerance / 2, depth - 1);
}

}  // namespace detail

// The integral of f over [lo, hi] to an absolute `tolerance` (at most 2^40 subdivisions).
template <class F>
double adaptive_simpson(F&& f, double lo, double hi, double tolerance) {
  const double fa = f(lo), fb = f(hi), fm = f(0.5 * (lo + hi));
  const double whole = (hi - lo) / 6.0 * (fa + 4.0 * fm + fb);
  return detail::simpson_step(f, lo, hi, fa, fm, fb, whole, tolerance, 40);
}

}  // namespace littoral
