#include "core/closest_match.hpp"

#include <gtest/gtest.h>

#include <array>

namespace littoral {
namespace {

struct DistanceCase {
  const char* a;
  const char* b;
  std::size_t distance;
};

TEST(ClosestMatchTest, EditDistanceTable) {
  const DistanceCase cases[] = {
      {"", "", 0},          {"abc", "", 3},           {"", "abc", 3},
      {"terrain", "terrain", 0}, {"terain", "terrain", 1}, {"fov_x_dge", "fov_x_deg", 2},
      {"kitten", "sitting", 3},  {"flaw", "lawn", 2},
  };
  for (const DistanceCase& c : cases) {
    EXPECT_EQ(edit_distance(c.a, c.b), c.distance) << c.a << " -> " << c.b;
    EXPECT_EQ(edit_distance(c.b, c.a), c.distance) << "symmetry " << c.a << " -> " << c.b;
  }
}

TEST(ClosestMatchTest, SuggestsPlausibleTyposOnly) {
  constexpr std::array<std::string_view, 4> keys{"terrain", "sensor", "output", "sun"};
  EXPECT_EQ(closest_match("terain", keys), "terrain");
  EXPECT_EQ(closest_match("sensors", keys), "sensor");
  EXPECT_EQ(closest_match("outptu", keys), "output");
  EXPECT_FALSE(closest_match("camera_rig", keys).has_value());
}

}  // namespace
}  // namespace littoral
