#pragma once
// Which frames of a scenario one `littoral render` writes: a range from
// --frames A:B and a shard from --shard i/N. Shards split the range into N contiguous blocks as
// even as possible (block i: [A + floor(i M / N), A + floor((i + 1) M / N)), M = B - A), so
// every frame belongs to exactly one shard and a shard renders consecutive frames (the clipmap
// streams toroidally between them). A frame's bytes depend only on the scene and its number.

#include <string_view>

namespace littoral {

struct FrameRange {
  int begin = 0;  // first frame
  int end = 1;    // one past the last
  int size() const { return end - begin; }
};

struct Shard {
  int index = 0;  // 0-based, below count (a Slurm array task id from 0)
  int count = 1;
};

// "A:B" (frames A to B - 1), "A:" (to the end), ":B", or "A" (one frame), within
// [0, frame_count). Throws InputError naming --frames, the text and what was expected.
FrameRange parse_frame_range(std::string_view text, int frame_count);

// "i/N" with 0 <= i < N. Throws InputError naming --shard.
Shard parse_shard(std::string_view text);

// The block of `range` that shard `shard` renders (possibly empty when N exceeds the frames).
FrameRange shard_frames(const FrameRange& range, const Shard& shard);

}  // namespace littoral
