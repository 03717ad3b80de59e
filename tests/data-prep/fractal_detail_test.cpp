// The benchmark's refined DEM: a plane refines to itself (no roughness, no detail, Catmull-Rom
// reproduces it); detail is seeded, deterministic and of the amplitude the octaves add; no-data
// stays where it was; the real Lanjarón DTM refined x2 keeps its CRS, its mean height and its
// no-data share, with half the pixel size.

#include "data-prep/fractal_detail.hpp"
#include "data-prep/prep_fixtures.hpp"
#include "core/counter_rng.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace littoral::prep {
namespace {

FloatGrid plane(int w, int h) {
  FloatGrid g{w, h, {}};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) g.values.push_back(static_cast<float>(100.0 + 3.0 * x - 2.0 * y));
  }
  return g;
}

TEST(FractalDetail, APlaneRefinesToItself) {
  const FloatGrid refined = refine_with_detail(plane(12, 9), DetailOptions{4, 7, 0.8});
  ASSERT_EQ(refined.width, 48);
  ASSERT_EQ(refined.height, 36);
  EXPECT_EQ(grid_roughness(plane(12, 9)), 0.0);
  for (int y = 0; y < refined.height; ++y) {
    for (int x = 0; x < refined.width; ++x) {
      // The refined cell's centre in source cells, clamped to the grid's outer cell centres.
      const double u = std::clamp((x + 0.5) / 4 - 0.5, 0.0, 11.0), v = std::clamp((y + 0.5) / 4 - 0.5, 0.0, 8.0);
      if (u <= 1.0 || v <= 1.0 || u >= 10.0 || v >= 7.0) continue;   // edges clamp the stencil
      ASSERT_NEAR(refined.at(x, y), 100.0 + 3.0 * u - 2.0 * v, 1e-4) << x << "," << y;
    }
  }
}

TEST(FractalDetail, DetailIsSeededAndHasTheOctavesAmplitude) {
  // A rough source: independent normal heights, sigma 10 m.
  FloatGrid rough{40, 40, {}};
  for (int k = 0; k < 1600; ++k) {
    rough.values.push_back(static_cast<float>(10.0 * random_normal_pair({3, 1, static_cast<std::uint64_t>(k)}).first));
  }
  const double sigma = grid_roughness(rough);
  EXPECT_NEAR(sigma, 10.0 * std::sqrt(1.25), 1.0);   // var(c - mean of 4) = (1 + 1/4) var
  const DetailOptions a{8, 1, 0.8}, b{8, 2, 0.8};
  const FloatGrid ra = refine_with_detail(rough, a), again = refine_with_detail(rough, a),
                  rb = refine_with_detail(rough, b);
  EXPECT_EQ(ra.values, again.values);
  double diff = 0.0, expected = 0.0;
  for (std::size_t k = 0; k < ra.values.size(); ++k) diff += std::pow(double{ra.values[k]} - rb.values[k], 2);
  // Two seeds' detail differs by sqrt(2) times one detail's RMS. Each octave's value noise,
  // smoothstep-interpolated, keeps a share of its lattice variance between 0.3 and 1.
  for (int k = 1; k <= 3; ++k) expected += std::pow(sigma * std::pow(2.0, -0.8 * k), 2);
  const double rms = std::sqrt(diff / static_cast<double>(ra.values.size()) / 2.0);
  EXPECT_GT(rms, std::sqrt(0.3 * expected));
  EXPECT_LT(rms, std::sqrt(expected));
}

TEST(FractalDetail, NoDataStaysNoData) {
  FloatGrid g = plane(10, 10);
  g.values[5 * 10 + 5] = std::nanf("");
  g.values[2 * 10 + 7] = 1000.0f;   // some roughness, so detail is added
  const FloatGrid r = refine_with_detail(g, DetailOptions{4, 1, 0.8});
  int missing = 0;
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      const bool inside = x / 4 == 5 && y / 4 == 5;
      EXPECT_EQ(std::isnan(r.at(x, y)), inside) << x << "," << y;
      missing += std::isnan(r.at(x, y));
    }
  }
  EXPECT_EQ(missing, 16);
}

TEST(FractalDetail, RefinesTheRealDtmIntoAGeoTiff) {
  const auto dir = littoral::test::fresh_output_dir("fractal_detail");
  const auto out = dir / "lanjaron_x2.tif";
  write_refined_dem(test::lanjaron_dem(), out, DetailOptions{2, 5, 0.8});
  const auto source = test::read_float(test::lanjaron_dem());
  const auto refined = test::read_float(out.string());
  ASSERT_EQ(refined.width, 2 * source.width);
  ASSERT_EQ(refined.height, 2 * source.height);
  double a = 0.0, b = 0.0;
  std::size_t na = 0, nb = 0;
  for (const float h : source.values) if (h > -1000.0f) { a += h; ++na; }
  for (const float h : refined.values) if (h > -1000.0f) { b += h; ++nb; }
  EXPECT_EQ(nb, 4 * na);   // the DTM has no holes; the refined one has none either
  EXPECT_NEAR(b / static_cast<double>(nb), a / static_cast<double>(na), 0.5);
  using terrain::detail::open_raster;
  std::array<double, 6> gs{}, gr{};
  open_raster(test::lanjaron_dem())->GetGeoTransform(gs.data());
  open_raster(out.string())->GetGeoTransform(gr.data());
  EXPECT_DOUBLE_EQ(gr[0], gs[0]);
  EXPECT_DOUBLE_EQ(gr[1], gs[1] / 2);
  EXPECT_DOUBLE_EQ(gr[5], gs[5] / 2);
  EXPECT_TRUE(open_raster(out.string())->GetSpatialRef()->IsSame(open_raster(test::lanjaron_dem())->GetSpatialRef()));
  EXPECT_THROW(write_refined_dem(dir / "missing.tif", dir / "never.tif", DetailOptions{}), DataError);
  EXPECT_FALSE(std::filesystem::exists(dir / "never.tif"));
}

}  // namespace
}  // namespace littoral::prep
