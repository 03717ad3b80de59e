#include "core/frame_selection.hpp"

#include "core/error.hpp"

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>

namespace littoral {
namespace {

std::optional<int> parse_int(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

[[noreturn]] void fail(const char* option, std::string_view text, const std::string& expected) {
  throw InputError(std::string(option) + " " + std::string(text) + ": expected " + expected);
}

}  // namespace

FrameRange parse_frame_range(std::string_view text, int frame_count) {
  const std::string expected = "A:B, A:, :B or A with 0 <= A < B <= " +
                               std::to_string(frame_count) + " (the scene's frame count)";
  const std::size_t colon = text.find(':');
  FrameRange range{0, frame_count};
  if (colon == std::string_view::npos) {
    const auto frame = parse_int(text);
    if (!frame) fail("--frames", text, expected);
    range = {*frame, *frame + 1};
  } else {
    const std::string_view first = text.substr(0, colon), last = text.substr(colon + 1);
    if (!first.empty()) {
      const auto value = parse_int(first);
      if (!value) fail("--frames", text, expected);
      range.begin = *value;
    }
    if (!last.empty()) {
      const auto value = parse_int(last);
      if (!value) fail("--frames", text, expected);
      range.end = *value;
    }
  }
  if (range.begin < 0 || range.end > frame_count || range.begin >= range.end) {
    fail("--frames", text, expected);
  }
  return range;
}

Shard parse_shard(std::string_view text) {
  const std::string expected = "i/N with 0 <= i < N (shard i of N, counted from 0)";
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) fail("--shard", text, expected);
  const auto index = parse_int(text.substr(0, slash));
  const auto count = parse_int(text.substr(slash + 1));
  if (!index || !count || *count < 1 || *index < 0 || *index >= *count) {
    fail("--shard", text, expected);
  }
  return {*index, *count};
}

FrameRange shard_frames(const FrameRange& range, const Shard& shard) {
  const auto size = static_cast<std::int64_t>(range.size());
  const auto at = [&](std::int64_t i) {
    return range.begin + static_cast<int>(i * size / shard.count);
  };
  return {at(shard.index), at(shard.index + 1)};
}

}  // namespace littoral
