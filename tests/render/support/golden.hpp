#pragma once
// Golden-image comparison with written-down tolerances. A channel passes when at most
// `allowed_fraction` of its values differ by more than `pixel_tolerance` (a NaN on one side only
// counts as differing: local outliers such as silhouette pixels), and the mean absolute
// difference of the other values is within `mean_tolerance` (a shift of the whole image). On
// failure the actual image and a difference image are written under the build tree's
// test-output/golden, and scripts/accept-goldens.sh copies actual images over the goldens.

#include "output/frame_images.hpp"

#include <filesystem>
#include <string>

namespace littoral::test {

struct ChannelTolerance {
  double pixel_tolerance;
  double allowed_fraction;
  double mean_tolerance;
};

struct GoldenResult {
  bool passed = true;
  std::string report;  // one line per channel: max, mean, share of differing pixels
};

// Compares two images of the same size and channels (no files involved).
GoldenResult compare_images(const output::FrameImages& actual, const output::FrameImages& golden,
                            const ChannelTolerance& range, const ChannelTolerance& visual,
                            output::FrameImages* diff = nullptr);

// Compares with tests/golden/<name>.exr; writes actual and diff images on failure.
GoldenResult compare_with_golden(const std::string& name, const output::FrameImages& actual,
                                 const ChannelTolerance& range, const ChannelTolerance& visual);

output::FrameImages read_exr_images(const std::filesystem::path& path);  // empty if unreadable

std::filesystem::path golden_dir();          // tests/golden
std::filesystem::path golden_output_dir();   // <build>/test-output/golden

}  // namespace littoral::test
