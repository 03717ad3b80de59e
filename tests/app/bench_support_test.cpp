// The benchmarks' error measures on images whose answer is known by hand.

#include "app/bench_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace littoral::app {
namespace {

TEST(BenchSupportTest, AFootprintIsTheMeanAndTheNearestOfItsRays) {
  // Two 2 x 2 pixels side by side, 2 x 2 rays each: the left one all hits, the right one half sky.
  output::FrameImages fine;
  fine.width = 4;
  fine.height = 2;
  const float sky = std::nanf("");
  fine.range_m = {10.0f, 12.0f, 20.0f, sky,
                  14.0f, 16.0f, sky, 30.0f};
  const FootprintRanges f = footprint_ranges(fine, 2);
  ASSERT_EQ(f.mean_m.size(), 2u);
  EXPECT_FLOAT_EQ(f.mean_m[0], 13.0f);
  EXPECT_FLOAT_EQ(f.nearest_m[0], 10.0f);
  EXPECT_TRUE(std::isnan(f.mean_m[1])) << "a silhouette has no one mean";
  EXPECT_FLOAT_EQ(f.nearest_m[1], 20.0f);
}

TEST(BenchSupportTest, PercentilesCountThePixelsBothSee) {
  std::vector<float> reference(100), test(100);
  for (int k = 0; k < 100; ++k) {
    reference[static_cast<std::size_t>(k)] = 100.0f;
    test[static_cast<std::size_t>(k)] = 100.0f + 0.02f * static_cast<float>(k);  // errors 0 ... 1.98 m
  }
  reference[7] = std::nanf("");
  const ErrorPercentiles e = error_percentiles(reference, test);
  EXPECT_EQ(e.pixels, 99u);
  EXPECT_NEAR(e.p50_m, 1.00, 0.021);
  EXPECT_NEAR(e.p95_m, 1.88, 0.021);
  EXPECT_NEAR(e.over_1m_share, 49.0 / 99.0, 1e-9);  // 1.02 ... 1.98 m
}

}  // namespace
}  // namespace littoral::app
