// The scene frame against independent references: closed-form ECEF and ENU, GeographicLib's
// geodesics for distances, and PROJ's transverse Mercator (a different algorithm, via GDAL).

#include "geo/scene_frame.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <array>
#include <cmath>
#include <memory>

namespace littoral::geo {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kRoundTripTolerance_m = 1e-3;  // the 1 mm within 100 km

const GeographicLib::Geodesic& geodesic() { return GeographicLib::Geodesic::WGS84(); }

double distance_m(const GeodeticPosition& a, const GeodeticPosition& b) {
  double s12 = 0.0;
  geodesic().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12);
  return std::hypot(s12, a.height_m - b.height_m);
}

GeodeticPosition travel(const GeodeticPosition& from, double azimuth_deg, double distance,
                        double height_m) {
  GeodeticPosition to;
  geodesic().Direct(from.lat_deg, from.lon_deg, azimuth_deg, distance, to.lat_deg, to.lon_deg);
  to.height_m = height_m;
  return to;
}

// ECEF by the textbook formula: X = (N + h) cos(lat) cos(lon), ..., Z = (N (1 - e²) + h) sin(lat).
glm::dvec3 closed_form_ecef(const GeodeticPosition& p) {
  const double e2 = kF * (2.0 - kF);
  const double lat = p.lat_deg * kPi / 180.0, lon = p.lon_deg * kPi / 180.0;
  const double n = kA / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
  return {(n + p.height_m) * std::cos(lat) * std::cos(lon),
          (n + p.height_m) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - e2) + p.height_m) * std::sin(lat)};
}

glm::dvec3 closed_form_enu(const GeodeticPosition& anchor, const GeodeticPosition& p) {
  const double lat = anchor.lat_deg * kPi / 180.0, lon = anchor.lon_deg * kPi / 180.0;
  const glm::dvec3 d = closed_form_ecef(p) - closed_form_ecef(anchor);
  const glm::dvec3 east(-std::sin(lon), std::cos(lon), 0.0);
  const glm::dvec3 north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon),
                         std::cos(lat));
  const glm::dvec3 up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  return {glm::dot(d, east), glm::dot(d, north), glm::dot(d, up)};
}

struct AnchorCase {
  const char* name;
  GeodeticPosition anchor;
};

const AnchorCase kAnchors[] = {
    {"lanjaron", {36.958, -3.459, 0.0}},
    {"equator_greenwich", {0.0, 0.0, 0.0}},
    {"southern_pacific", {-45.0, 170.0, 120.0}},
    {"near_north_pole", {89.9, 30.0, 0.0}},
    {"near_south_pole", {-89.9, -60.0, 2800.0}},
    {"antimeridian_east", {10.0, 179.95, 0.0}},
    {"antimeridian_west", {60.0, -179.99, -30.0}},
};

class SceneFrameAnchorTest : public ::testing::TestWithParam<AnchorCase> {};

TEST_P(SceneFrameAnchorTest, AnchorIsTheOrigin) {
  const SceneFrame frame(GetParam().anchor);
  const LocalPosition local = frame.to_local(GetParam().anchor);
  EXPECT_NEAR(local.x_m, 0.0, 1e-9);
  EXPECT_NEAR(local.y_m, 0.0, 1e-9);
  const glm::dvec3 enu = frame.to_enu(GetParam().anchor);
  EXPECT_NEAR(glm::length(enu), 0.0, 1e-6);
  EXPECT_NEAR(frame.scale_at(GetParam().anchor), 1.0, 1e-12);
}

TEST_P(SceneFrameAnchorTest, RoundTripsWithinOneMillimetreOutTo100km) {
  const SceneFrame frame(GetParam().anchor);
  for (const double distance : {1.0, 1e3, 1e4, 5e4, 1e5}) {
    for (double azimuth = 0.0; azimuth < 360.0; azimuth += 30.0) {
      const GeodeticPosition point = travel(GetParam().anchor, azimuth, distance, 1234.5);
      const LocalPosition local = frame.to_local(point);
      EXPECT_LT(distance_m(frame.to_geodetic(local), point), kRoundTripTolerance_m)
          << "geodetic round trip at " << distance << " m, azimuth " << azimuth;
      const LocalPosition again = frame.to_local(frame.to_geodetic(local));
      EXPECT_LT(std::hypot(again.x_m - local.x_m, again.y_m - local.y_m), kRoundTripTolerance_m);
      const GeodeticPosition from_ecef = frame.ecef_to_geodetic(frame.to_ecef(point));
      EXPECT_LT(distance_m(from_ecef, point), kRoundTripTolerance_m);
      const GeodeticPosition from_enu = frame.enu_to_geodetic(frame.local_to_enu(local));
      EXPECT_LT(distance_m(from_enu, point), kRoundTripTolerance_m);
    }
  }
}

TEST_P(SceneFrameAnchorTest, EcefAndEnuMatchClosedForms) {
  const SceneFrame frame(GetParam().anchor);
  for (const double distance : {0.0, 1e4, 1e5}) {
    const GeodeticPosition point = travel(GetParam().anchor, 63.0, distance, 500.0);
    const glm::dvec3 ecef = frame.to_ecef(point);
    EXPECT_LT(glm::length(ecef - closed_form_ecef(point)), 1e-6);
    const glm::dvec3 enu = frame.to_enu(point);
    EXPECT_LT(glm::length(enu - closed_form_enu(GetParam().anchor, point)), 1e-6);
  }
}

TEST_P(SceneFrameAnchorTest, AgreesWithProjTransverseMercator) {
  const SceneFrame frame(GetParam().anchor);
  OGRSpatialReference geographic, projected;
  geographic.SetWellKnownGeogCS("WGS84");
  geographic.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  ASSERT_EQ(projected.importFromProj4(frame.proj_definition().c_str()), OGRERR_NONE);
  projected.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<OGRCoordinateTransformation> transform(
      OGRCreateCoordinateTransformation(&geographic, &projected));
  ASSERT_TRUE(transform);
  for (const double distance : {1e3, 3e4, 1e5}) {
    for (double azimuth = 15.0; azimuth < 360.0; azimuth += 45.0) {
      const GeodeticPosition point = travel(GetParam().anchor, azimuth, distance, 0.0);
      double x = point.lon_deg, y = point.lat_deg;
      ASSERT_TRUE(transform->Transform(1, &x, &y));
      const LocalPosition local = frame.to_local(point);
      EXPECT_LT(std::hypot(local.x_m - x, local.y_m - y), 1e-3)
          << "PROJ tmerc at " << distance << " m, azimuth " << azimuth;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Anchors, SceneFrameAnchorTest, ::testing::ValuesIn(kAnchors),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

// On the central meridian the map frame's northing is the meridian arc from the anchor.
TEST(SceneFrameTest, NorthingOnCentralMeridianIsMeridianArc) {
  const GeodeticPosition anchor{36.958, -3.459, 0.0};
  const SceneFrame frame(anchor);
  for (const double distance : {1e3, 5e4, 1e5}) {
    const GeodeticPosition north = travel(anchor, 0.0, distance, 0.0);
    const LocalPosition local = frame.to_local(north);
    EXPECT_NEAR(local.x_m, 0.0, 1e-6);
    EXPECT_NEAR(local.y_m, distance, 1e-6);
  }
}

// At 10 km the surface lies about d²/2R = 7.8 m below the tangent plane (docs/design.md).
TEST(SceneFrameTest, EnuShowsEarthCurvature) {
  const GeodeticPosition anchor{0.0, 0.0, 0.0};
  const SceneFrame frame(anchor);
  const glm::dvec3 east = frame.local_to_enu({10000.0, 0.0, 0.0});
  EXPECT_NEAR(east.z, -10000.0 * 10000.0 / (2.0 * kA), 0.01);
  EXPECT_NEAR(east.z, -7.84, 0.01);
}

TEST(SceneFrameTest, LevelFrameAtAnchorIsIdentityAndTurnsWithDistance) {
  const GeodeticPosition anchor{45.0, 7.0, 0.0};
  const SceneFrame frame(anchor);
  const glm::dmat3 at_anchor = frame.level_frame_in_enu(anchor);
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(at_anchor[c][r], c == r ? 1.0 : 0.0, 1e-12);
  }
  // 100 km north the local vertical is tilted north by 100 km / R (about 0.9 degrees).
  const GeodeticPosition north = travel(anchor, 0.0, 1e5, 0.0);
  const glm::dvec3 up = frame.level_frame_in_enu(north)[2];
  const double tilt_deg = std::atan2(up.y, up.z) * 180.0 / kPi;
  EXPECT_NEAR(tilt_deg, north.lat_deg - anchor.lat_deg, 1e-9);
}


// The map-to-ENU Jacobian against central differences of local_to_enu, far from the central
// meridian (where the meridian convergence and the scale factor are largest) and at the anchor.
TEST(SceneFrameTest, LocalJacobianMatchesFiniteDifferences) {
  const SceneFrame frame(GeodeticPosition{60.0, 10.0, 0.0});
  for (const LocalPosition& at : {LocalPosition{0.0, 0.0, 0.0}, LocalPosition{150e3, -80e3, 0.0},
                                  LocalPosition{-300e3, 200e3, 0.0}}) {
    glm::dmat3 jacobian;
    const glm::dvec3 enu = frame.local_to_enu(at, jacobian);
    const glm::dvec3 exact = frame.local_to_enu(at);
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(enu[r], exact[r], 1e-9);
    const double step = 1.0;
    const std::array<glm::dvec3, 3> offsets{glm::dvec3{step, 0, 0}, glm::dvec3{0, step, 0},
                                            glm::dvec3{0, 0, step}};
    for (int c = 0; c < 3; ++c) {
      const glm::dvec3 plus = frame.local_to_enu({at.x_m + offsets[c].x, at.y_m + offsets[c].y, at.z_m + offsets[c].z});
      const glm::dvec3 minus = frame.local_to_enu({at.x_m - offsets[c].x, at.y_m - offsets[c].y, at.z_m - offsets[c].z});
      const glm::dvec3 difference = (plus - minus) / (2.0 * step);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(jacobian[c][r], difference[r], 1e-7) << "column " << c << " row " << r;
      }
    }
    // Off the central meridian the grid is turned and scaled: the columns are not the axes.
    if (at.x_m != 0.0) {
      EXPECT_GT(std::abs(jacobian[0][1]), 1e-4);
    }
  }
}

}  // namespace
}  // namespace littoral::geo
