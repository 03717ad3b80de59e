// The fast lattice geodesy against the exact scene frame: the interpolation error of every field
// over lattices from 1 m to 1 km cells, out to 300 km from anchors in the tropics, at 70° N and
// on the antimeridian; and the same bits whatever rectangle a point is asked for.

#include "geo/frame_lattice.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace littoral::geo {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

struct Worst {
  double enu_m = 0.0, up = 0.0, jacobian = 0.0, lat_lon_m = 0.0;
};

double max_abs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// The worst error over a rectangle of `size` points whose corner lies `corner` points from the
// anchor, against the exact transform at every point.
Worst worst_error(const SceneFrame& frame, double spacing_m, std::int64_t corner, int size) {
  const int stride = FrameLattice::stride_for(spacing_m);
  const FrameLattice fast(frame, spacing_m, 0.5, stride, true);
  const FrameLattice exact(frame, spacing_m, 0.5, 1, true);
  const auto points = fast.evaluate(corner, -corner, size, size);
  Worst worst;
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      const LatticeGeodesy& p = points[static_cast<std::size_t>(j) * size + i];
      const LatticeGeodesy e = exact.exact(corner + i, -corner + j);
      worst.enu_m = std::max(worst.enu_m, max_abs(p.enu - e.enu));
      worst.up = std::max(worst.up, max_abs(p.up - e.up));
      worst.jacobian = std::max({worst.jacobian, max_abs(p.d_dx - e.d_dx), max_abs(p.d_dy - e.d_dy)});
      // On the ground: 111.3 km a degree of latitude, cos(lat) of that a degree of longitude.
      const double dlon = std::remainder(p.lon_deg - e.lon_deg, 360.0) * std::cos(e.lat_deg * kDegree);
      worst.lat_lon_m = std::max({worst.lat_lon_m, 111.3e3 * std::abs(p.lat_deg - e.lat_deg), 111.3e3 * std::abs(dlon)});
    }
  }
  return worst;
}

TEST(FrameLatticeTest, StridesKeepTheNodesAtMostTwoKilometresApart) {
  EXPECT_EQ(FrameLattice::stride_for(0.94), 64);
  EXPECT_EQ(FrameLattice::stride_for(30.0), 64);
  EXPECT_EQ(FrameLattice::stride_for(60.0), 32);
  EXPECT_EQ(FrameLattice::stride_for(480.0), 4);
  EXPECT_EQ(FrameLattice::stride_for(960.0), 2);
  EXPECT_EQ(FrameLattice::stride_for(3000.0), 1);
}

TEST(FrameLatticeTest, InterpolationErrorIsUnderATenthOfAMillimetreOutTo300Km) {
  for (const GeodeticPosition anchor : {GeodeticPosition{19.3, -155.2, 0.0}, GeodeticPosition{70.0, 20.0, 0.0},
                                        GeodeticPosition{-16.5, 179.95, 0.0}}) {
    const SceneFrame frame(anchor);
    for (const double spacing : {1.0, 30.0, 240.0, 960.0}) {
      // Near the anchor, and a rectangle reaching ~300 km out (at the coarsest cells).
      for (const double reach_m : {0.0, std::min(300e3, 250.0 * spacing)}) {
        const auto corner = static_cast<std::int64_t>(reach_m / spacing);
        const Worst w = worst_error(frame, spacing, corner, 40);
        SCOPED_TRACE(testing::Message() << "anchor " << anchor.lat_deg << ", " << anchor.lon_deg << "; cells "
                                        << spacing << " m, " << reach_m / 1e3 << " km out");
        EXPECT_LT(w.enu_m, 1e-4);
        EXPECT_LT(w.lat_lon_m, 1e-4);
        EXPECT_LT(w.up, 1e-10);
        EXPECT_LT(w.jacobian, 1e-10);
      }
    }
  }
}

TEST(FrameLatticeTest, APointHasTheSameBitsInAnyRectangle) {
  const SceneFrame frame({19.3, -155.2, 0.0});
  const FrameLattice lattice(frame, 30.0, 0.5, FrameLattice::stride_for(30.0), true);
  const auto whole = lattice.evaluate(-100, 37, 130, 90);
  const auto strip = lattice.evaluate(-3, 50, 1, 20);  // column 97 of the whole, rows 13-32
  for (int j = 0; j < 20; ++j) {
    const LatticeGeodesy& a = whole[static_cast<std::size_t>(13 + j) * 130 + 97];
    const LatticeGeodesy& b = strip[static_cast<std::size_t>(j)];
    EXPECT_EQ(a.enu, b.enu);
    EXPECT_EQ(a.up, b.up);
    EXPECT_EQ(a.d_dx, b.d_dx);
    EXPECT_EQ(a.lat_deg, b.lat_deg);
    EXPECT_EQ(a.lon_deg, b.lon_deg);
  }
}

TEST(FrameLatticeTest, NodesAreExact) {
  const SceneFrame frame({19.3, -155.2, 0.0});
  const FrameLattice lattice(frame, 30.0, 0.5, 64, false);
  const auto points = lattice.evaluate(-64, 0, 129, 1);
  for (const int i : {0, 64, 128}) {
    const LatticeGeodesy e = lattice.exact(i - 64, 0);
    EXPECT_EQ(points[static_cast<std::size_t>(i)].enu, e.enu);
    EXPECT_EQ(points[static_cast<std::size_t>(i)].lat_deg, e.lat_deg);
  }
}

}  // namespace
}  // namespace littoral::geo
