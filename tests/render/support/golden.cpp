#include "render/support/golden.hpp"

#include "output/frame_writer.hpp"
#include "support/test_paths.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace littoral::test {
namespace {

}  // namespace

output::FrameImages read_exr_images(const std::filesystem::path& path) {
  output::FrameImages images;
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) return images;
  const OIIO::ImageSpec& spec = input->spec();
  images.width = spec.width;
  images.height = spec.height;
  std::vector<float> pixels(images.pixel_count() * static_cast<std::size_t>(spec.nchannels));
  input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  const auto channels = static_cast<std::size_t>(spec.nchannels);
  const int range = spec.channelindex("range");
  const int red = spec.channelindex("R"), green = spec.channelindex("G"), blue = spec.channelindex("B");
  for (std::size_t p = 0; p < images.pixel_count(); ++p) {
    if (range >= 0) images.range_m.push_back(pixels[p * channels + static_cast<std::size_t>(range)]);
    if (red >= 0) {
      for (const int c : {red, green, blue}) {
        images.visual_rgb.push_back(pixels[p * channels + static_cast<std::size_t>(c)]);
      }
    }
  }
  return images;
}

namespace {

struct ChannelDifference {
  double max = 0.0;
  double mean = 0.0;
  double differing_fraction = 0.0;
};

ChannelDifference difference(const std::vector<float>& actual, const std::vector<float>& golden,
                             double pixel_tolerance, std::vector<float>& diff) {
  ChannelDifference result;
  std::size_t compared = 0, differing = 0;
  double sum = 0.0;
  diff.assign(actual.size(), 0.0f);
  for (std::size_t i = 0; i < actual.size(); ++i) {
    const bool a_nan = std::isnan(actual[i]), g_nan = std::isnan(golden[i]);
    if (a_nan || g_nan) {
      if (a_nan != g_nan) {
        ++differing;
        diff[i] = std::numeric_limits<float>::infinity();
      }
      continue;
    }
    const double d = std::abs(static_cast<double>(actual[i]) - golden[i]);
    diff[i] = static_cast<float>(d);
    result.max = std::max(result.max, d);
    if (d > pixel_tolerance) {
      ++differing;
    } else {
      sum += d;
      ++compared;
    }
  }
  result.mean = compared ? sum / static_cast<double>(compared) : 0.0;
  result.differing_fraction =
      actual.empty() ? 0.0 : static_cast<double>(differing) / static_cast<double>(actual.size());
  return result;
}

std::string describe(const char* channel, const ChannelDifference& d, const ChannelTolerance& t) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%s: max %.6g, %.4f%% of values off by > %.6g (limit %.4f%%), mean of the rest %.6g (limit %.6g)\n",
                channel, d.max, 100.0 * d.differing_fraction, t.pixel_tolerance,
                100.0 * t.allowed_fraction, d.mean, t.mean_tolerance);
  return line;
}

bool within(const ChannelDifference& d, const ChannelTolerance& t) {
  return d.mean <= t.mean_tolerance && d.differing_fraction <= t.allowed_fraction;
}

}  // namespace

std::filesystem::path golden_dir() { return source_dir() / "tests/golden"; }

std::filesystem::path golden_output_dir() {
  return output_dir("golden");
}

GoldenResult compare_images(const output::FrameImages& actual, const output::FrameImages& golden,
                            const ChannelTolerance& range, const ChannelTolerance& visual,
                            output::FrameImages* diff) {
  GoldenResult result;
  output::FrameImages scratch = actual;
  output::FrameImages& difference_image = diff ? *diff : scratch;
  difference_image = actual;
  const ChannelDifference range_difference =
      difference(actual.range_m, golden.range_m, range.pixel_tolerance, difference_image.range_m);
  result.report += describe("range_m", range_difference, range);
  result.passed = within(range_difference, range);
  if (actual.has_visual()) {
    const ChannelDifference visual_difference = difference(
        actual.visual_rgb, golden.visual_rgb, visual.pixel_tolerance, difference_image.visual_rgb);
    result.report += describe("visual", visual_difference, visual);
    result.passed = result.passed && within(visual_difference, visual);
  }
  return result;
}

GoldenResult compare_with_golden(const std::string& name, const output::FrameImages& actual,
                                 const ChannelTolerance& range, const ChannelTolerance& visual) {
  GoldenResult result;
  const output::FrameImages golden = read_exr_images(golden_dir() / (name + ".exr"));
  const bool found = golden.width > 0;
  const std::filesystem::path actual_path = golden_output_dir() / (name + ".actual.exr");
  if (!found || golden.width != actual.width || golden.height != actual.height ||
      golden.has_visual() != actual.has_visual() || golden.has_range() != actual.has_range()) {
    output::write_exr(actual_path, actual, name);
    result.passed = false;
    result.report = "golden " + (golden_dir() / (name + ".exr")).string() +
                    " is missing or differs in size or channels; actual written to " +
                    actual_path.string() + " (scripts/accept-goldens.sh accepts it)\n";
    return result;
  }
  output::FrameImages diff;
  result = compare_images(actual, golden, range, visual, &diff);
  if (!result.passed) {
    output::write_exr(actual_path, actual, name);
    output::write_exr(golden_output_dir() / (name + ".diff.exr"), diff, name + " |difference|");
    result.report += "actual and diff written to " + golden_output_dir().string() + "\n";
  }
  return result;
}

}  // namespace littoral::test
