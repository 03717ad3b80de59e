#include "core/order_statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

namespace littoral {
namespace {

// 1 .. n in a shuffled order: the k-th smallest (0-based) is k + 1.
std::vector<double> shuffled(int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  std::iota(v.begin(), v.end(), 1.0);
  std::shuffle(v.begin(), v.end(), std::mt19937(12345));
  return v;
}

TEST(OrderStatisticsTest, KthSmallestOfAShuffledRange) {
  for (const std::size_t k : {0u, 1u, 17u, 98u, 99u}) {
    std::vector<double> v = shuffled(100);
    EXPECT_EQ(kth_smallest(std::span(v), k), static_cast<double>(k + 1));
  }
}

TEST(OrderStatisticsTest, NearestRankIsCeilOfQNAndAlwaysOneOfTheValues) {
  std::vector<double> twenty = shuffled(20);
  EXPECT_EQ(nearest_rank(std::span(twenty), 0.95), 19.0);  // ceil(19) = 19th
  std::vector<double> hundred = shuffled(100);
  EXPECT_EQ(nearest_rank(std::span(hundred), 0.95), 95.0);
  std::vector<double> seven = shuffled(7);
  EXPECT_EQ(nearest_rank(std::span(seven), 0.95), 7.0);  // ceil(6.65) = 7th
  EXPECT_EQ(nearest_rank(std::span(seven), 0.5), 4.0);   // ceil(3.5) = 4th
  EXPECT_EQ(nearest_rank(std::span(seven), 1.0), 7.0);
  std::vector<double> one{3.5};
  EXPECT_EQ(nearest_rank(std::span(one), 0.01), 3.5);
}

TEST(OrderStatisticsTest, UpperMedianOfOddAndEvenCounts) {
  std::vector<float> odd{5.0f, 1.0f, 3.0f};
  EXPECT_EQ(upper_median(std::span(odd)), 3.0f);
  std::vector<double> even = shuffled(10);
  EXPECT_EQ(upper_median(std::span(even)), 6.0);  // 5 and 6 in the middle: the upper
}

TEST(OrderStatisticsTest, EmptyValuesAndBadQuantilesAreRefused) {
  std::vector<double> none;
  EXPECT_ANY_THROW(upper_median(std::span(none)));
  std::vector<double> some = shuffled(4);
  EXPECT_ANY_THROW(nearest_rank(std::span(some), 0.0));
  EXPECT_ANY_THROW(nearest_rank(std::span(some), 1.5));
}

}  // namespace
}  // namespace littoral
