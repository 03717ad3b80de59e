// The water pass's field texels (ocean/field_texels.hpp): the channels in their places and each
// mip level the midpoint of its four parents, down to one texel.

#include "ocean/field_texels.hpp"

#include "ocean/dispersion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace littoral::ocean {
namespace {

TEST(FieldTexelsTest, MipLevelsFollowOneAnotherAndHalveByTheMidpointOfFourParents) {
  EXPECT_EQ(mip_offset(8, 2, 0), 0u);
  EXPECT_EQ(mip_offset(8, 2, 1), 128u);
  EXPECT_EQ(mip_offset(8, 2, 4), 128u + 32u + 8u + 2u);
  EXPECT_EQ(mip_level_count(1), 1);
  EXPECT_EQ(mip_level_count(8), 4);
  EXPECT_EQ(mip_level_count(256), 9);
  // 4 x 4 of two channels: x + 4 y and its negative; exact in float.
  std::vector<float> level(32), next(8);
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      level[2 * (4 * j + i)] = static_cast<float>(i + 4 * j);
      level[2 * (4 * j + i) + 1] = -static_cast<float>(i + 4 * j);
    }
  }
  next_mip_level(level.data(), 4, 2, next.data());
  // Texel (1, 0) of the next level: parents 2, 3, 6, 7.
  EXPECT_FLOAT_EQ(next[2], 4.5f);
  EXPECT_FLOAT_EQ(next[3], -4.5f);
  EXPECT_FLOAT_EQ(next[6], 12.5f);  // (1, 1): parents 10, 11, 14, 15
}

TEST(FieldTexelsTest, ACascadesFieldsAndFoamLandInTheirChannelsAndTheCoarsestIsTheirMean) {
  SeaState sea;
  const std::vector<CascadeSpec> specs = plan_cascades(sea, 32, 1);
  WaveCascade cascade(sea, specs[0], kDeep, 4, 0, CascadeOptions{1.0, false});
  cascade.evaluate(3.0);
  std::vector<float> foam(32 * 32);
  for (std::size_t i = 0; i < foam.size(); ++i) foam[i] = static_cast<float>(i % 7) / 7.0f;
  FieldTexels t;
  field_texels(cascade, foam.data(), t);
  ASSERT_EQ(t.levels, 6);
  ASSERT_EQ(t.displacement.size(), mip_offset(32, 4, 6));
  const std::size_t s = 5 * 32 + 9;
  EXPECT_EQ(t.displacement[4 * s], cascade.field(Field::kDispX)[s]);
  EXPECT_EQ(t.displacement[4 * s + 1], cascade.field(Field::kDispY)[s]);
  EXPECT_EQ(t.displacement[4 * s + 2], cascade.field(Field::kHeight)[s]);
  EXPECT_EQ(t.displacement[4 * s + 3], foam[s]);
  EXPECT_EQ(t.slopes[2 * s + 1], cascade.field(Field::kSlopeY)[s]);
  // The one texel of the last level averages the whole plane: the height's mean is its k = 0
  // mode, zero; the foam's is its own mean.
  double foam_mean = 0.0;
  for (const float f : foam) foam_mean += f / static_cast<double>(foam.size());
  const float* last = t.displacement.data() + mip_offset(32, 4, 5);
  EXPECT_NEAR(last[2], 0.0, 1e-5);
  EXPECT_NEAR(last[3], foam_mean, 1e-6);
  // Without foam, the channel is zero.
  field_texels(cascade, nullptr, t);
  EXPECT_EQ(t.displacement[4 * s + 3], 0.0f);
}

}  // namespace
}  // namespace littoral::ocean
