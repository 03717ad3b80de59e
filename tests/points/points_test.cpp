// The ladar's point clouds without GL: GPS time against the calendar and the leap seconds,
// the CRS names, the transforms against GeographicLib and PROJ, one point per detected return
// with its labels, and the LAS 1.4 and PLY bytes against the formats' layouts (read back by a
// reader of the tests' own, las_test_reader.hpp).

#include "points/classification.hpp"
#include "points/frame_points.hpp"
#include "points/gps_time.hpp"
#include "points/ladar_points.hpp"
#include "points/point_crs.hpp"
#include "points/point_files.hpp"
#include "points/las_test_reader.hpp"

#include "core/error.hpp"
#include "lcc/material_class.hpp"

#include <GeographicLib/UTMUPS.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace littoral::points {
namespace {

using ::testing::HasSubstr;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(GpsTimeTest, CountsDaysAndLeapSecondsFromTheGpsEpoch) {
  EXPECT_EQ(gps_seconds_of_utc("1980-01-06T00:00:00Z"), 0.0);
  EXPECT_EQ(gps_seconds_of_utc("2017-01-01T00:00:00Z"), 1167264018.0);  // 18 leap seconds
  EXPECT_EQ(gps_seconds_of_utc("2016-12-31T23:59:59Z"), 1167264016.0);  // 17 before it
  EXPECT_EQ(gps_seconds_of_utc("2026-12-17T12:00:00.5Z"), 1481544018.5);
  for (const char* bad : {"", "2026-12-17", "2026-13-01T00:00:00Z", "1979-12-31T00:00:00Z",
                          "2026-12-17T12:00:00", "2026-12-17T12:00:00Zx"}) {
    EXPECT_FALSE(gps_seconds_of_utc(bad).has_value()) << bad;
  }
}

TEST(GpsTimeTest, AdjustedTimeAndItsCalendarDay) {
  EXPECT_EQ(adjusted_gps_time(std::nullopt, 12.5), 12.5);
  EXPECT_EQ(adjusted_gps_time(std::string("2017-01-01T00:00:00Z"), 2.0), 167264020.0);
  const CalendarDay day = utc_day_of_adjusted_gps(0.0);  // GPS 1e9 s: 2011-09-14T01:46:25Z
  EXPECT_EQ(day.year, 2011);
  EXPECT_EQ(day.day_of_year, 257);
  const CalendarDay leap = utc_day_of_adjusted_gps(167264017.0);  // 2016-12-31T23:59:59Z
  EXPECT_EQ(leap.year, 2016);
  EXPECT_EQ(leap.day_of_year, 366);
}

TEST(PointCrsTest, NamesParse) {
  EXPECT_EQ(parse_crs("UTM")->kind, CrsKind::kUtm);
  EXPECT_EQ(parse_crs("ecef")->kind, CrsKind::kEcef);
  EXPECT_EQ(parse_crs("EPSG:4978")->kind, CrsKind::kEcef);
  EXPECT_EQ(parse_crs("epsg:25830")->epsg, 25830);
  EXPECT_EQ(to_string(*parse_crs("EPSG:25830")), "EPSG:25830");
  for (const char* bad : {"", "EPSG:", "EPSG:-3", "EPSG:12x", "wgs84", "epsg 4326"}) {
    EXPECT_FALSE(parse_crs(bad).has_value()) << bad;
  }
  EXPECT_TRUE(crs_known({CrsKind::kEpsg, 25830}));
  EXPECT_FALSE(crs_known({CrsKind::kEpsg, 999999}));
  const geo::SceneFrame frame({36.958, -3.459, 0.0});
  EXPECT_THROW(PointTransform({CrsKind::kEpsg, 999999}, frame), InputError);
}

TEST(PointCrsTest, TransformsAgreeWithGeographicLibAndProj) {
  const geo::SceneFrame frame({36.958, -3.459, 100.0});
  const glm::dvec3 enu(1234.5, -2345.25, 812.0);
  const GeodeticPosition g = frame.enu_to_geodetic(enu);
  const PointTransform utm({CrsKind::kUtm, 0}, frame);
  EXPECT_EQ(utm.name(), "EPSG:32630");
  EXPECT_THAT(utm.wkt(), HasSubstr("UTM zone 30N"));
  int zone = 0;
  bool north = true;
  double x = 0, y = 0;
  GeographicLib::UTMUPS::Forward(g.lat_deg, g.lon_deg, zone, north, x, y);
  const glm::dvec3 u = utm(enu);
  EXPECT_NEAR(u.x, x, 1e-6);
  EXPECT_NEAR(u.y, y, 1e-6);
  EXPECT_NEAR(u.z, g.height_m, 1e-6);
  // The same zone through PROJ, and ETRS89 / UTM 30N (the Spanish national grid) within the
  // datums' zero transformation.
  for (const int code : {32630, 25830}) {
    const glm::dvec3 p = PointTransform({CrsKind::kEpsg, code}, frame)(enu);
    EXPECT_NEAR(p.x, x, 1e-3) << code;
    EXPECT_NEAR(p.y, y, 1e-3) << code;
    EXPECT_NEAR(p.z, g.height_m, 1e-3) << code;
  }
  const PointTransform ecef({CrsKind::kEcef, 4978}, frame);
  EXPECT_LT(glm::length(ecef(enu) - frame.to_ecef(g)), 1e-9);
  const PointTransform geographic({CrsKind::kEpsg, 4326}, frame);
  EXPECT_TRUE(geographic.geographic());
  const glm::dvec3 lonlat = geographic(enu);
  EXPECT_NEAR(lonlat.x, g.lon_deg, 1e-9);
  EXPECT_NEAR(lonlat.y, g.lat_deg, 1e-9);
  EXPECT_EQ(PointTransform({CrsKind::kEnu, 0}, frame)(enu), enu);
  const LocalPosition local = frame.to_local(g);
  const glm::dvec3 l = PointTransform({CrsKind::kLocal, 0}, frame)(enu);
  EXPECT_NEAR(l.x, local.x_m, 1e-9);
  EXPECT_NEAR(l.y, local.y_m, 1e-9);
}

TEST(ClassificationTest, MaterialsMapOntoAsprsClasses) {
  EXPECT_EQ(asprs_class(static_cast<float>(lcc::Material::kSeaWater)), 9);
  EXPECT_EQ(asprs_class(static_cast<float>(lcc::Material::kBareRock)), 2);
  EXPECT_EQ(asprs_class(static_cast<float>(lcc::Material::kGrassland)), 3);
  EXPECT_EQ(asprs_class(static_cast<float>(lcc::Material::kShrubland)), 4);
  EXPECT_EQ(asprs_class(static_cast<float>(lcc::Material::kMixedForest)), 5);
  EXPECT_EQ(asprs_class(static_cast<float>(lcc::Material::kUrbanDense)), 6);
  EXPECT_EQ(asprs_class(static_cast<float>(lcc::Material::kVesselHull)), kClassVessel);
  EXPECT_EQ(asprs_class(130.0f), kClassVessel);
  EXPECT_EQ(asprs_class(kNaN), kClassHighNoise);
  EXPECT_EQ(asprs_class(255.0f), kClassUnclassified);
  EXPECT_THAT(classification_table(), HasSubstr("1,sea_water,9,water\n"));
}

// A 2 x 2 ladar with subsamples: (0,0) one return that is first, strongest and last; (1,0)
// three returns, the strongest the second; (0,1) a false alarm; (1,1) nothing.
ladar::LadarImages two_by_two() {
  ladar::LadarImages images;
  images.subsamples = 2;
  const auto fill = [](ladar::EchoImages& e, std::vector<float> range, std::vector<float> number,
                       std::vector<float> material) {
    e.ideal_range_m = range;
    e.intensity = {1e-6f, 2e-6f, 3e-7f, kNaN};
    e.number = number;
    e.material = material;
    e.incidence_deg = {10.0f, 20.0f, kNaN, kNaN};
  };
  images.range_m = {100.0f, 120.0f, 80.0f, kNaN};
  images.valid = {1.0f, 1.0f, 1.0f, 0.0f};
  images.returns = {1.0f, 3.0f, 1.0f, 0.0f};
  images.intensity = {1e-6f, 2e-6f, 3e-7f, 1e-9f};
  images.first_m = {100.0f, 110.0f, 80.0f, kNaN};
  images.strongest_m = {100.0f, 120.0f, 80.0f, kNaN};
  images.last_m = {100.0f, 130.0f, 80.0f, kNaN};
  fill(images.chosen, {100.0f, 120.0f, kNaN, kNaN}, {1, 2, 1, kNaN}, {1, 130, kNaN, kNaN});
  fill(images.first, {100.0f, 110.0f, kNaN, kNaN}, {1, 1, 1, kNaN}, {1, 15, kNaN, kNaN});
  fill(images.strongest, {100.0f, 120.0f, kNaN, kNaN}, {1, 2, 1, kNaN}, {1, 130, kNaN, kNaN});
  fill(images.last, {100.0f, 130.0f, kNaN, kNaN}, {1, 3, 1, kNaN}, {1, 8, kNaN, kNaN});
  return images;
}

struct Fixture {
  geo::SceneFrame frame{{36.958, -3.459, 0.0}};
  geo::PinholeIntrinsics intrinsics{2, 2, 30.0};
  geo::SensorPose pose = geo::make_sensor_pose(frame, {36.958, -3.459, 1000.0}, {0.0, -90.0, 0.0});
  PointTransform enu{{CrsKind::kEnu, 0}, frame};
};

TEST(LadarPointsTest, OnePointPerDetectedReturnWithItsLabels) {
  const Fixture f;
  BoatOfMaterial boats(256, -1);
  boats[130] = 1;
  const auto points = ladar_points(two_by_two(), f.intrinsics, f.pose, f.enu, 42.0, boats);
  ASSERT_EQ(points.size(), 5u);  // 1 + 3 + 1 (the false alarm)
  EXPECT_EQ(points[0].number_of_returns, 1);
  EXPECT_EQ(points[0].classification, 9);
  for (int k = 1; k <= 3; ++k) {
    const LadarPoint& p = points[static_cast<std::size_t>(k)];
    EXPECT_EQ(p.column, 1);
    EXPECT_EQ(p.row, 0);
    EXPECT_EQ(p.return_number, k);
    EXPECT_EQ(p.number_of_returns, 3);
    EXPECT_FLOAT_EQ(p.range_m, 100.0f + 10.0f * static_cast<float>(k));
  }
  EXPECT_EQ(points[1].classification, 5);
  EXPECT_EQ(points[2].classification, kClassVessel);
  EXPECT_EQ(points[2].boat, 1);
  EXPECT_EQ(points[2].material, 130);
  EXPECT_EQ(points[3].classification, 2);
  EXPECT_EQ(points[4].classification, kClassHighNoise);
  EXPECT_TRUE(std::isnan(points[4].ideal_range_m));
  EXPECT_EQ(points[4].material, 255);
  EXPECT_EQ(points[4].boat, -1);
  for (const LadarPoint& p : points) {
    EXPECT_EQ(p.gps_time_s, 42.0);
    // At the measured range along the pixel's ray.
    const glm::dvec3 ray = geo::pixel_ray(f.intrinsics, f.pose, {p.column + 0.5, p.row + 0.5});
    EXPECT_LT(glm::length(p.position - (f.pose.position_enu + static_cast<double>(p.range_m) * ray)), 1e-9);
  }
  // Nadir: the left column looks left of the axis.
  EXPECT_LT(points[0].scan_angle_deg, 0.0f);
  EXPECT_GT(points[1].scan_angle_deg, 0.0f);
}

PointFileInfo info_for(const PointTransform& crs) {
  PointFileInfo info;
  info.crs_wkt = crs.wkt();
  info.crs_name = crs.name();
  info.epoch = "scene time";
  info.source_id = 7;
  info.sensor = "nadir";
  info.frame = 7;
  info.gps_time_s = 0.0;
  return info;
}

TEST(LasFileTest, HeaderVlrsAndPointsFollowTheLas14Layout) {
  const Fixture f;
  const PointTransform ecef({CrsKind::kEcef, 4978}, f.frame);
  const auto points = ladar_points(two_by_two(), f.intrinsics, f.pose, ecef, 42.0, {});
  const test::LasFile las = test::parse_las(las_bytes(points, info_for(ecef)));
  const auto& b = las.bytes;
  EXPECT_EQ(test::text_at(b, 0, 4), "LASF");
  EXPECT_EQ(test::at<std::uint16_t>(b, 4), 7);        // file source id
  EXPECT_EQ(test::at<std::uint16_t>(b, 6), 1 | 16);   // adjusted GPS time, WKT
  EXPECT_EQ(test::at<std::uint8_t>(b, 24), 1);
  EXPECT_EQ(test::at<std::uint8_t>(b, 25), 4);
  EXPECT_EQ(test::at<std::uint16_t>(b, 90), 257);     // 2011-09-14
  EXPECT_EQ(test::at<std::uint16_t>(b, 92), 2011);
  EXPECT_EQ(las.header_size(), 375);
  EXPECT_EQ(las.format(), 6);
  EXPECT_EQ(las.record_length(), 30 + 23);
  EXPECT_EQ(test::at<std::uint32_t>(b, 107), 0u);     // legacy counts: zero for format 6
  for (int r = 0; r < 5; ++r) EXPECT_EQ(test::at<std::uint32_t>(b, 111 + 4 * static_cast<std::size_t>(r)), 0u);
  EXPECT_EQ(test::at<std::uint64_t>(b, 227), 0u);
  EXPECT_EQ(test::at<std::uint32_t>(b, 243), 0u);
  EXPECT_EQ(las.point_count(), 5u);
  EXPECT_EQ(las.by_return(1), 3u);
  EXPECT_EQ(las.by_return(2), 1u);
  EXPECT_EQ(las.by_return(3), 1u);
  EXPECT_EQ(las.point_offset() + 5u * las.record_length(), b.size());
  ASSERT_EQ(las.vlrs.size(), 4u);
  const test::LasVlr* wkt = las.vlr("LASF_Projection", 2112);
  ASSERT_NE(wkt, nullptr);
  EXPECT_THAT(test::text_at(wkt->data, 0, wkt->data.size()), HasSubstr("4978"));
  EXPECT_EQ(wkt->data.back(), 0);  // NUL-terminated
  const test::LasVlr* extra = las.vlr("LASF_Spec", 4);
  ASSERT_NE(extra, nullptr);
  ASSERT_EQ(extra->data.size(), 8u * 192u);
  EXPECT_EQ(test::text_at(extra->data, 4, 32), "range");
  EXPECT_EQ(test::at<std::uint8_t>(extra->data, 2), 9);  // float
  EXPECT_EQ(test::text_at(extra->data, 7 * 192 + 4, 32), "column");
  EXPECT_NE(las.vlr("littoral", 1), nullptr);
  ASSERT_NE(las.vlr("littoral", 2), nullptr);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const test::LasPoint& p = las.points[k];
    EXPECT_LT(std::abs(p.x - points[k].position.x), 5.01e-5);
    EXPECT_LT(std::abs(p.y - points[k].position.y), 5.01e-5);
    EXPECT_LT(std::abs(p.z - points[k].position.z), 5.01e-5);
    EXPECT_EQ(p.return_number, points[k].return_number);
    EXPECT_EQ(p.number_of_returns, points[k].number_of_returns);
    EXPECT_EQ(p.classification, points[k].classification);
    EXPECT_EQ(p.gps_time, 42.0);
    EXPECT_EQ(p.source_id, 7);
    EXPECT_EQ(test::at<float>(p.extra, 0), points[k].range_m);
    EXPECT_EQ(test::at<std::uint16_t>(p.extra, 21), points[k].column);
    for (int axis = 0; axis < 3; ++axis) {
      const double value = axis == 0 ? p.x : axis == 1 ? p.y : p.z;
      EXPECT_GE(value, las.min(axis) - 5.01e-5);
      EXPECT_LE(value, las.max(axis) + 5.01e-5);
    }
  }
  EXPECT_EQ(las.points[1].intensity, 65535);  // the frame's brightest
  EXPECT_EQ(las_bytes(points, info_for(ecef)), las.bytes);  // the same bytes again
}

TEST(PlyFileTest, HeaderDeclaresTheBinaryRecords) {
  const Fixture f;
  const auto points = ladar_points(two_by_two(), f.intrinsics, f.pose, f.enu, 42.0, {});
  const std::vector<std::uint8_t> bytes = ply_bytes(points, info_for(f.enu));
  const std::string text(bytes.begin(), bytes.end());
  const std::size_t end = text.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  const std::string header = text.substr(0, end);
  EXPECT_EQ(header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_THAT(header, HasSubstr("element vertex 5\n"));
  const std::size_t body = end + std::string("end_header\n").size();
  constexpr std::size_t kRecord = 4 * 8 + 5 * 4 + 2 * 2 + 4 + 2;
  ASSERT_EQ(bytes.size() - body, 5 * kRecord);
  EXPECT_EQ(test::at<double>(bytes, body), points[0].position.x);
  EXPECT_EQ(test::at<double>(bytes, body + 24), 42.0);
  EXPECT_EQ(test::at<std::uint8_t>(bytes, body + kRecord + 56), 1);      // return number
  EXPECT_EQ(test::at<std::int16_t>(bytes, body + 4 * kRecord + 60), -1);  // boat
}

}  // namespace
}  // namespace littoral::points
