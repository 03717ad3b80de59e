#pragma once
// Order statistics of a sample, each found in linear time by std::nth_element (which reorders
// the values it is given): the k-th smallest, the upper median and the nearest-rank quantile
// (the ceil(q n)-th smallest of n values, so that the 0.95 quantile of 20 values is their 19th
// smallest, one of the values and never an interpolation between two).

#include "core/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

namespace littoral {

// The k-th smallest of `values` (0-based).
template <typename T>
T kth_smallest(std::span<T> values, std::size_t k) {
  LITTORAL_CHECK(k < values.size(), "a rank within the values");
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(k);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

// The (n/2)-th smallest (0-based) of n > 0 values: the median of an odd count, the upper of the
// two middle values of an even one.
template <typename T>
T upper_median(std::span<T> values) {
  return kth_smallest(values, values.size() / 2);
}

// The nearest-rank q-quantile of n > 0 values, q in (0, 1]: the ceil(q n)-th smallest (1-based).
template <typename T>
T nearest_rank(std::span<T> values, double q) {
  LITTORAL_CHECK(q > 0.0 && q <= 1.0, "a quantile in (0, 1]");
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return kth_smallest(values, std::max<std::size_t>(rank, 1) - 1);
}

}  // namespace littoral
