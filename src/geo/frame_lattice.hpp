#pragma once
// The scene frame's geodesy over a regular lattice of map points, fast: for point (i, j) at map
// position (i s + o, j s + o) its latitude and longitude, its ENU position on the ellipsoid, the
// local up (d ENU / dh: ENU is exactly linear in the ellipsoidal height, so the point at height
// h is enu + h up) and, if asked, the map-to-ENU Jacobian's horizontal columns
// (SceneFrame::local_to_enu). These are exact (GeographicLib) at every stride-th point, the
// nodes, and Catmull-Rom interpolated between them. They are smooth functions of the map
// position (the exact transverse Mercator's inverse, then a rigid ECEF-to-ENU map): their third
// derivatives are of order 1/R^2, so the interpolation error grows as the cube of the node
// spacing — with nodes 2 km apart, ENU within 6 um and the latitude and longitude within 45 um on
// the ground (70 N; 4 um in the tropics), out to 240 km from the anchor (geo/frame_lattice_test).
//
// A point's value depends on the nodes around it only, never on which rectangle it was asked
// for: a clipmap level filled whole or strip by strip holds the same bits.

#include "geo/scene_frame.hpp"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace littoral::geo {

struct LatticeGeodesy {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  glm::dvec3 enu{0.0};   // the point on the ellipsoid (h = 0) in the anchor's ENU frame
  glm::dvec3 up{0.0};    // d ENU / dh: the ellipsoid's normal there, in ENU
  glm::dvec3 d_dx{0.0};  // d ENU / dx and d ENU / dy (map metres): with_jacobian only
  glm::dvec3 d_dy{0.0};
};

class FrameLattice {
 public:
  // `frame` must outlive this. stride >= 1 (1: every point exact).
  FrameLattice(const SceneFrame& frame, double spacing_m, double offset_m, int stride,
               bool with_jacobian);

  // The stride for a lattice of `spacing_m` whose nodes should stand at most `max_node_m` apart
  // (a power of two, at least 1, at most 64).
  static int stride_for(double spacing_m, double max_node_m = kMaxNodeSpacing_m);
  // The node spacing at which the interpolation error stays under 0.1 mm within 300 km of the
  // anchor (measured: geo/frame_lattice_test).
  static constexpr double kMaxNodeSpacing_m = 2048.0;

  // The points i in [x0, x0 + width), j in [y0, y0 + height), a row at a time: the nodes
  // around the rectangle are evaluated once, each row() interpolates one row of points.
  class Rectangle {
   public:
    using Values = std::array<double, 14>;  // lat, lon - anchor, enu, up, d_dx, d_dy
    // Row j (0 ... height - 1) of the rectangle, i from x0; valid until the next call.
    const std::vector<LatticeGeodesy>& row(int j);

   private:
    friend class FrameLattice;
    Rectangle(const FrameLattice& lattice, std::int64_t x0, std::int64_t y0, int width);
    const FrameLattice* lattice_;
    std::int64_t x0_, y0_, a0_ = 0, b0_ = 0;
    std::size_t columns_ = 0;
    std::vector<Values> nodes_;       // node (a0 + a, b0 + b) at b * columns + a
    std::vector<Values> row_values_;  // the nodes' columns interpolated to the row
    std::vector<LatticeGeodesy> row_;
  };
  Rectangle rectangle(std::int64_t x0, std::int64_t y0, int width, int height) const;
  // The same, whole, row-major (i fastest).
  std::vector<LatticeGeodesy> evaluate(std::int64_t x0, std::int64_t y0, int width, int height) const;
  // One point, exact (what the nodes hold).
  LatticeGeodesy exact(std::int64_t i, std::int64_t j) const;

 private:
  const SceneFrame* frame_;
  double spacing_m_;
  double offset_m_;
  int stride_;
  bool with_jacobian_;
};

}  // namespace littoral::geo
