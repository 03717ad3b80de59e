// EGM96 undulations against NGA's published check values for the model (computed from the
// spherical harmonics). The 15' grid interpolated bilinearly agrees with them to 0.06 m at
// these points; the tolerance is 0.1 m.

#include "terrain/geoid.hpp"

#include <gtest/gtest.h>

namespace littoral::terrain {
namespace {

struct GeoidCase {
  const char* name;
  double lat_deg;
  double lon_deg;
  double undulation_m;
  double tolerance_m;
};

const GeoidCase kCases[] = {
    {"central_usa", 38.6281550, 269.7791550, -31.628, 0.1},
    {"brazil", -14.6212170, 305.0211140, -2.969, 0.1},
    {"mongolia", 46.8743190, 102.4487290, -43.575, 0.1},
    {"australia", -23.6174460, 133.8747120, 15.871, 0.1},
    {"greenwich_north", 38.6254730, 359.9995000, 50.066, 0.1},
    {"gulf_of_guinea", -0.4667440, 0.0023000, 17.329, 0.1},
};

TEST(GeoidTest, MatchesNgaCheckValues) {
  const Egm96Geoid geoid = Egm96Geoid::load();
  for (const GeoidCase& c : kCases) {
    EXPECT_NEAR(geoid.undulation_m(c.lat_deg, c.lon_deg), c.undulation_m, c.tolerance_m) << c.name;
  }
}

TEST(GeoidTest, ContinuousAcrossTheAntimeridianAndAtThePoles) {
  const Egm96Geoid geoid = Egm96Geoid::load();
  EXPECT_NEAR(geoid.undulation_m(10.0, 179.999), geoid.undulation_m(10.0, -179.999), 0.01);
  EXPECT_NEAR(geoid.undulation_m(10.0, 540.0), geoid.undulation_m(10.0, 180.0), 1e-9);
  EXPECT_NEAR(geoid.undulation_m(90.0, 0.0), geoid.undulation_m(90.0, 123.0), 1e-3);
  EXPECT_NEAR(geoid.undulation_m(90.0, 0.0), 13.606, 0.01);    // NGA: N at the north pole
  EXPECT_NEAR(geoid.undulation_m(-90.0, 0.0), -29.534, 0.01);  // and at the south pole
}

}  // namespace
}  // namespace littoral::terrain
