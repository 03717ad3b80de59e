#pragma once
// A smooth map of 3-D points (a CRS transform over one frame's extent: UTM, a transverse
// Mercator map frame, any PROJ CRS) replaced by a polynomial of total degree 3 in each output,
// so that a frame's hundred thousand points cost some eight hundred exact transforms (the fit's
// nodes and its checks) instead of one each.
// The polynomial is the least-squares fit on a 6 x 6 x 6 tensor grid of Chebyshev nodes over
// the points' bounding box: the Chebyshev products T_i(x) T_j(y) T_k(z) are orthogonal on that
// grid (discrete orthogonality at the zeros of T_6; Mason & Handscomb 2003, "Chebyshev
// Polynomials"), so each coefficient is a plain weighted sum and no system is solved. Over a
// few kilometres the map's fourth-order terms are below a micrometre (the transverse Mercator
// series, Karney 2011, is ~x^4 / R^3); the fit is nevertheless used only where its error,
// measured against the exact map between the nodes and at a sample of the points themselves, is
// within a tolerance — otherwise the caller is told to transform exactly. Plain C++.

#include <glm/vec3.hpp>

#include <array>
#include <functional>
#include <optional>
#include <span>

namespace littoral::points {

class FittedMap {
 public:
  using Exact = std::function<void(std::span<glm::dvec3>)>;  // in place, in one batch
  static constexpr int kNodes = 6;  // per axis
  static constexpr int kTerms = 20;  // i + j + k <= 3

  // The fit of `exact` over the bounding box of `points` (each axis widened to at least 2 m),
  // when its largest error per output axis, checked at the midpoints between the nodes and at up
  // to 256 of the points, is within `tolerance`; nothing otherwise (or for no points).
  static std::optional<FittedMap> fit(const Exact& exact, std::span<const glm::dvec3> points,
                                      const glm::dvec3& tolerance);

  glm::dvec3 operator()(const glm::dvec3& p) const;
  // The largest error per axis found by the checks (output units).
  const glm::dvec3& checked_error() const { return checked_error_; }

 private:
  glm::dvec3 centre_{0.0}, inverse_half_{1.0};
  glm::dvec3 value_at_centre_{0.0};  // subtracted before fitting, so the sums add small numbers
  std::array<glm::dvec3, kTerms> coefficients_{};
  glm::dvec3 checked_error_{0.0};
};

}  // namespace littoral::points
