#pragma once
// zeroth_moment() on the project's adaptive Simpson quadrature (core/quadrature.hpp).

#include "core/quadrature.hpp"

namespace littoral::ocean {

template <class Spectrum>
double zeroth_moment(Spectrum&& s, double lo, double hi, double tolerance) {
  return adaptive_simpson(s, lo, hi, tolerance);
}

}  // namespace littoral::ocean
