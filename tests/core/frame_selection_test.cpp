// --frames and --shard: every spelling, every refusal, and shards that cover a range exactly
// once in contiguous blocks of near-equal size.

#include "core/frame_selection.hpp"

#include "core/error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

namespace littoral {
namespace {

using ::testing::HasSubstr;

TEST(FrameSelectionTest, ParsesEveryForm) {
  const auto check = [](const char* text, int begin, int end) {
    const FrameRange r = parse_frame_range(text, 100);
    EXPECT_EQ(r.begin, begin) << text;
    EXPECT_EQ(r.end, end) << text;
  };
  check("10:20", 10, 20);
  check("10:", 10, 100);
  check(":5", 0, 5);
  check(":", 0, 100);
  check("42", 42, 43);
  const Shard s = parse_shard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
}

TEST(FrameSelectionTest, RefusesWhatIsNotARangeOrShard) {
  for (const char* text : {"20:10", "5:5", "-1:3", "0:101", "100", "a:b", "1.5", "", "3:4:5"}) {
    try {
      parse_frame_range(text, 100);
      ADD_FAILURE() << "accepted --frames " << text;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("--frames"));
      EXPECT_THAT(e.what(), HasSubstr("B <= 100"));
    }
  }
  for (const char* text : {"8/8", "-1/4", "1/0", "2", "a/b", "1/2/3", "1 /2"}) {
    try {
      parse_shard(text);
      ADD_FAILURE() << "accepted --shard " << text;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("--shard"));
      EXPECT_THAT(e.what(), HasSubstr("0 <= i < N"));
    }
  }
}

TEST(FrameSelectionTest, ShardsCoverTheRangeOnceInContiguousBlocks) {
  for (const int count : {1, 2, 3, 7, 25, 40}) {
    const FrameRange range{5, 30};
    std::vector<int> hits(40, 0);
    int previous_end = range.begin;
    for (int i = 0; i < count; ++i) {
      const FrameRange block = shard_frames(range, {i, count});
      EXPECT_EQ(block.begin, previous_end);
      EXPECT_LE(block.size(), (range.size() + count - 1) / count);
      EXPECT_GE(block.size(), range.size() / count);
      for (int f = block.begin; f < block.end; ++f) ++hits[static_cast<std::size_t>(f)];
      previous_end = block.end;
    }
    EXPECT_EQ(previous_end, range.end);
    for (int f = 0; f < 40; ++f) EXPECT_EQ(hits[static_cast<std::size_t>(f)], f >= 5 && f < 30 ? 1 : 0);
  }
}

}  // namespace
}  // namespace littoral
