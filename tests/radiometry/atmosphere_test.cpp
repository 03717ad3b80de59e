// Atmospheric transmission: Beer-Lambert against its closed form and numerical integration, and
// the CSV table: exact at its grid points, trilinear between, clamped outside, strict on input.

#include "core/error.hpp"
#include "core/quadrature.hpp"
#include "radiometry/atmosphere.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace littoral::radiometry {
namespace {

using ::testing::HasSubstr;

TEST(AtmosphereTest, HomogeneousBeerLambert) {
  const BeerLambert air{koschmieder_extinction(23000.0), std::numeric_limits<double>::infinity(), 2.0};
  const PathOptics p = beer_lambert(air, 0.0, 500.0, 10000.0);
  EXPECT_NEAR(p.transmission, std::exp(-3.912 / 23000.0 * 10000.0), 1e-14);
  EXPECT_NEAR(p.path_radiance, (1.0 - p.transmission) * 2.0, 1e-14);
  // At the meteorological range the transmission is the 2 % contrast threshold.
  EXPECT_NEAR(beer_lambert(air, 0.0, 0.0, 23000.0).transmission, 0.02, 1e-4);
}

TEST(AtmosphereTest, ExponentialProfileMatchesTheIntegral) {
  const BeerLambert air{2e-4, 8000.0, 0.0};
  for (const auto& [z1, z2, r] : {std::tuple{0.0, 3000.0, 12000.0}, std::tuple{9000.0, 20.0, 25000.0},
                                  std::tuple{500.0, 500.0, 7000.0}, std::tuple{100.0, 100.001, 50.0}}) {
    // Straight path: altitude linear in the distance along it.
    const double depth = adaptive_simpson(
        [&](double s) { return air.extinction_per_m * std::exp(-(z1 + (z2 - z1) * s / r) / 8000.0); },
        0.0, r, 1e-12);
    EXPECT_NEAR(beer_lambert(air, z1, z2, r).transmission, std::exp(-depth), 1e-10)
        << z1 << " " << z2 << " " << r;
  }
}

TEST(AtmosphereTest, SunTransmissionIsTheColumnAboveAlongTheSunsSlant) {
  const BeerLambert air{1.5e-4, 8000.0, 0.0};
  const SlantPath path(air);
  const double elevation = 0.6;
  const SunPath sun = path.sun_path(elevation);
  for (const double z : {0.0, 350.0, 2400.0}) {
    // Ten scale heights of air above z, crossed at the sun's elevation.
    const double depth = adaptive_simpson(
        [&](double h) { return air.extinction_per_m * std::exp(-(z + h) / 8000.0); }, 0.0, 80000.0,
        1e-13);
    EXPECT_NEAR(path.sun_transmission(z, sun), std::exp(-depth / std::sin(elevation)), 1e-12) << z;
  }
  EXPECT_EQ(path.sun_transmission(0.0, path.sun_path(-0.1)), 0.0);
  // No scale height: the slant through 100 km of sea-level air.
  const SlantPath homogeneous(BeerLambert{1e-5, std::numeric_limits<double>::infinity(), 0.0});
  EXPECT_NEAR(homogeneous.sun_transmission(500.0, elevation), std::exp(-1.0 / std::sin(elevation)),
              1e-14);
}

TEST(AtmosphereTest, ALitPathIsThePathAndTheSunsTransmissionBitForBit) {
  const SlantPath path(BeerLambert{2e-4, 8000.0, 1.7});
  const SunPath sun = path.sun_path(0.4);
  for (const auto& [zs, zt, r] :
       {std::tuple{2300.0, 800.0, 4000.0}, std::tuple{100.0, 900.0, 3000.0},
        std::tuple{500.0, 500.0, 7000.0}, std::tuple{60.0, 0.0, 60.0}}) {
    const LitPath lit = path.lit_path(zs, zt, r, sun);
    EXPECT_EQ(lit.sensor.transmission, path.path(zs, zt, r).transmission) << zs << " " << zt;
    EXPECT_EQ(lit.sensor.path_radiance, path.path(zs, zt, r).path_radiance);
    EXPECT_EQ(lit.sun_transmission, path.sun_transmission(zt, sun));
  }
  EXPECT_EQ(path.lit_path(100.0, 0.0, 100.0, path.sun_path(-0.2)).sun_transmission, 0.0);
}

std::filesystem::path table_file(const std::string& name, const std::string& text) {
  return test::write_text_file("atmosphere", name, text);
}

std::string grid_csv() {
  std::string text = "slant_range_m,sensor_altitude_m,target_altitude_m,transmission,path_radiance\n";
  for (double zs : {0.0, 1000.0}) {
    for (double zt : {0.0, 100.0}) {
      for (double r : {0.0, 5000.0, 20000.0}) {
        const double tau = std::exp(-r * (1e-4 - 2e-8 * zs - 1e-7 * zt));
        text += std::to_string(r) + "," + std::to_string(zs) + "," + std::to_string(zt) + "," +
                std::to_string(tau) + "," + std::to_string(3.0 * (1 - tau)) + "\n";
      }
    }
  }
  return text;
}

TEST(AtmosphereTest, TableIsExactAtGridPointsAndTrilinearBetween) {
  const AtmosphereTable table = AtmosphereTable::read_csv(table_file("grid.csv", grid_csv()));
  ASSERT_EQ(table.slant_ranges().size(), 3u);
  const double at_grid = std::exp(-5000.0 * (1e-4 - 2e-8 * 1000.0 - 1e-7 * 100.0));
  EXPECT_NEAR(table.at(1000.0, 100.0, 5000.0).transmission, at_grid, 1e-6);
  const PathOptics a = table.at(0.0, 0.0, 5000.0), b = table.at(0.0, 0.0, 20000.0);
  const PathOptics mid = table.at(0.0, 0.0, 12500.0);
  EXPECT_NEAR(mid.transmission, 0.5 * (a.transmission + b.transmission), 1e-12);
  EXPECT_NEAR(mid.path_radiance, 0.5 * (a.path_radiance + b.path_radiance), 1e-12);
  // Clamped outside the axes.
  EXPECT_NEAR(table.at(-50.0, 0.0, 1e6).transmission, b.transmission, 1e-12);
}

TEST(AtmosphereTest, MalformedTablesNameFileLineAndColumn) {
  struct Case {
    const char* name;
    std::string text;
    std::vector<const char*> parts;
  };
  const std::string header = "sensor_altitude_m,target_altitude_m,slant_range_m,transmission,path_radiance\n";
  const Case cases[] = {
      {"no_column.csv", "sensor_altitude_m,target_altitude_m,slant_range_m,transmission\n0,0,0,1\n",
       {"line 1", "no column 'path_radiance'"}},
      {"not_number.csv", header + "0,0,0,1,0\n0,0,abc,1,0\n", {"line 3", "slant_range_m", "'abc'"}},
      {"transmission.csv", header + "0,0,0,1.5,0\n", {"line 2", "transmission", "outside [0, 1]"}},
      {"repeated.csv", header + "0,0,0,1,0\n0,0,0,1,0\n", {"line 3", "repeated"}},
      {"holes.csv", header + "0,0,0,1,0\n1,0,0,1,0\n0,1,0,1,0\n1,1,0,1,0\n0,0,1,1,0\n1,0,1,1,0\n0,1,1,1,0\n",
       {"7 rows", "2 x 2 x 2"}},
      {"one_value.csv", header + "0,0,0,1,0\n0,0,5,1,0\n", {"fewer than two values"}},
  };
  for (const Case& c : cases) {
    const std::filesystem::path path = table_file(c.name, c.text);
    try {
      AtmosphereTable::read_csv(path);
      ADD_FAILURE() << c.name << " was accepted";
    } catch (const DataError& error) {
      EXPECT_THAT(error.what(), HasSubstr(path.string())) << c.name;
      for (const char* part : c.parts) EXPECT_THAT(error.what(), HasSubstr(part)) << c.name;
    }
  }
  EXPECT_THROW(AtmosphereTable::read_csv("/no/such/table.csv"), DataError);
}

}  // namespace
}  // namespace littoral::radiometry
