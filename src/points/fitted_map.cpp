#include "points/fitted_map.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace littoral::points {
namespace {

struct Term {
  int i, j, k;
};

constexpr std::array<Term, FittedMap::kTerms> kTermList = [] {
  std::array<Term, FittedMap::kTerms> terms{};
  std::size_t n = 0;
  for (int degree = 0; degree <= 3; ++degree) {
    for (int i = degree; i >= 0; --i) {
      for (int j = degree - i; j >= 0; --j) terms[n++] = {i, j, degree - i - j};
    }
  }
  return terms;
}();

// T_0..T_3 at t.
std::array<double, 4> chebyshev(double t) {
  const double t2 = 2.0 * t * t - 1.0;
  return {1.0, t, t2, 2.0 * t * t2 - t};
}

std::array<double, FittedMap::kNodes> nodes() {
  std::array<double, FittedMap::kNodes> x{};
  for (int k = 0; k < FittedMap::kNodes; ++k) {
    x[static_cast<std::size_t>(k)] = std::cos(std::numbers::pi * (k + 0.5) / FittedMap::kNodes);
  }
  return x;
}

// Where the checks sample each axis: both ends and the midpoints between the nodes, where an
// interpolant's error peaks.
std::vector<double> check_values() {
  const auto x = nodes();
  std::vector<double> values{1.0, -1.0};
  for (std::size_t k = 0; k + 1 < x.size(); ++k) values.push_back(0.5 * (x[k] + x[k + 1]));
  return values;
}

}  // namespace

std::optional<FittedMap> FittedMap::fit(const Exact& exact, std::span<const glm::dvec3> points,
                                        const glm::dvec3& tolerance) {
  if (points.empty()) return std::nullopt;
  glm::dvec3 lo = points.front(), hi = points.front();
  for (const glm::dvec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isfinite(lo[axis]) || !std::isfinite(hi[axis])) return std::nullopt;
  }
  FittedMap map;
  map.centre_ = 0.5 * (lo + hi);
  const glm::dvec3 half = glm::max(0.5 * (hi - lo), glm::dvec3(1.0));
  map.inverse_half_ = 1.0 / half;
  const auto node = nodes();
  const std::vector<double> checks = check_values();
  // One batch for the exact map: the centre, the nodes, the check grid, a sample of the points.
  std::vector<glm::dvec3> at{map.centre_};
  for (const double x : node) {
    for (const double y : node) {
      for (const double z : node) at.push_back(map.centre_ + half * glm::dvec3(x, y, z));
    }
  }
  const std::size_t first_check = at.size();
  for (const double x : checks) {
    for (const double y : checks) {
      for (const double z : checks) at.push_back(map.centre_ + half * glm::dvec3(x, y, z));
    }
  }
  const std::size_t stride = std::max<std::size_t>(1, points.size() / 256);
  for (std::size_t i = 0; i < points.size(); i += stride) at.push_back(points[i]);
  std::vector<glm::dvec3> values = at;
  exact(values);
  map.value_at_centre_ = values[0];
  // Coefficients: the grid sums of (value - centre value) T_i T_j T_k over the norms
  // (kNodes for degree 0 on an axis, kNodes / 2 otherwise).
  std::size_t index = 1;
  for (const double x : node) {
    const auto tx = chebyshev(x);
    for (const double y : node) {
      const auto ty = chebyshev(y);
      for (const double z : node) {
        const auto tz = chebyshev(z);
        const glm::dvec3 g = values[index++] - map.value_at_centre_;
        for (std::size_t t = 0; t < kTerms; ++t) {
          const Term& term = kTermList[t];
          map.coefficients_[t] += g * (tx[static_cast<std::size_t>(term.i)] * ty[static_cast<std::size_t>(term.j)] *
                                       tz[static_cast<std::size_t>(term.k)]);
        }
      }
    }
  }
  const auto norm = [](int degree) { return degree == 0 ? kNodes : 0.5 * kNodes; };
  for (std::size_t t = 0; t < kTerms; ++t) {
    const Term& term = kTermList[t];
    map.coefficients_[t] /= norm(term.i) * norm(term.j) * norm(term.k);
  }
  for (std::size_t c = first_check; c < at.size(); ++c) {
    map.checked_error_ = glm::max(map.checked_error_, glm::abs(map(at[c]) - values[c]));
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (!(map.checked_error_[axis] <= tolerance[axis])) return std::nullopt;
  }
  return map;
}

glm::dvec3 FittedMap::operator()(const glm::dvec3& p) const {
  const glm::dvec3 t = (p - centre_) * inverse_half_;
  const auto tx = chebyshev(t.x), ty = chebyshev(t.y), tz = chebyshev(t.z);
  glm::dvec3 sum(0.0);
#pragma GCC unroll 20  // the term list is a constant: unrolled, its indices fold away
  for (std::size_t n = 0; n < kTerms; ++n) {
    const Term& term = kTermList[n];
    sum += coefficients_[n] *
           (tx[static_cast<std::size_t>(term.i)] * ty[static_cast<std::size_t>(term.j)] * tz[static_cast<std::size_t>(term.k)]);
  }
  return value_at_centre_ + sum;
}

}  // namespace littoral::points
