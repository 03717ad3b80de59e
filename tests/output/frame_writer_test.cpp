// Frame outputs read back with OpenImageIO and nlohmann::json; all-or-nothing writing.

#include "core/error.hpp"
#include "output/atomic_files.hpp"
#include "output/colormap.hpp"
#include "output/file_names.hpp"
#include "output/frame_writer.hpp"
#include "support/test_paths.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

namespace littoral::output {
namespace {

FrameImages sample_images(bool with_visual) {
  FrameImages images;
  images.width = 5;
  images.height = 3;
  for (std::size_t i = 0; i < images.pixel_count(); ++i) {
    images.range_m.push_back(i == 7 ? std::numeric_limits<float>::quiet_NaN()
                                    : 100.0f + static_cast<float>(i));
    if (with_visual) {
      for (int c = 0; c < 3; ++c) images.visual_rgb.push_back(0.1f * static_cast<float>(c) + 0.01f * static_cast<float>(i));
    }
  }
  return images;
}

std::size_t files_in(const std::filesystem::path& directory) {
  return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(directory),
                                                std::filesystem::directory_iterator()));
}

TEST(FrameWriterTest, ExrHoldsNamedFloatChannelsAndNaN) {
  const auto path = test::fresh_output_dir("frame_writer_exr") / "frame.exr";
  const FrameImages images = sample_images(true);
  write_exr(path, images, "test");
  auto input = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(input);
  const OIIO::ImageSpec& spec = input->spec();
  EXPECT_EQ(spec.width, 5);
  EXPECT_EQ(spec.height, 3);
  ASSERT_EQ(spec.channelnames.size(), 4u);
  // OpenEXR stores channels sorted by name; look them up rather than assuming an order.
  std::vector<float> pixels(images.pixel_count() * 4);
  ASSERT_TRUE(input->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels.data()));
  const int range = spec.channelindex("range"), green = spec.channelindex("G");
  ASSERT_GE(range, 0);
  ASSERT_GE(green, 0);
  for (std::size_t p = 0; p < images.pixel_count(); ++p) {
    const float value = pixels[p * 4 + static_cast<std::size_t>(range)];
    if (p == 7) {
      EXPECT_TRUE(std::isnan(value));
    } else {
      EXPECT_EQ(value, images.range_m[p]);
    }
    EXPECT_EQ(pixels[p * 4 + static_cast<std::size_t>(green)], images.visual_rgb[p * 3 + 1]);
  }
  EXPECT_EQ(spec.format, OIIO::TypeDesc::FLOAT);
}

TEST(FrameWriterTest, RangePreviewCarriesALegendBar) {
  const auto path = test::fresh_output_dir("frame_writer_png") / "range.png";
  write_range_png(path, sample_images(false), 100.0, 114.0);
  auto input = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(input);
  EXPECT_GT(input->spec().width, 5);  // image plus legend
  EXPECT_EQ(input->spec().height, 3);
  EXPECT_EQ(input->spec().format, OIIO::TypeDesc::UINT8);
}

TEST(FrameWriterTest, WriteFrameWritesWhatTheSceneAsks) {
  const auto directory = test::fresh_output_dir("frame_writer_frame");
  OutputConfig output;
  output.images = {ImageKind::kRange};
  AtomicFileSet files;
  auto written = write_frame(files, directory, "cam", 3, sample_images(false), output);
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(written[0].filename(), "cam_000003.exr");
  EXPECT_EQ(written[1].filename(), "cam_000003_range.png");
  const std::uintmax_t exr_bytes = files.staged_bytes(written[0]);
  written.push_back(write_sidecar(files, directory, "cam", 3, nlohmann::json{{"frame", 3}}, written));
  EXPECT_EQ(written[2].filename(), "cam_000003.json");
  for (const auto& path : written) EXPECT_FALSE(std::filesystem::exists(path)) << "before commit";
  files.commit();
  for (const auto& path : written) EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(files_in(directory), 3u);  // no temporaries left
  std::ifstream json(written[2]);
  const nlohmann::json sidecar = nlohmann::json::parse(json);
  EXPECT_EQ(sidecar["frame"], 3);
  // The sidecar lists the frame's other files with their sizes.
  ASSERT_EQ(sidecar["files"].size(), 2u);
  EXPECT_EQ(sidecar["files"][0]["name"], "cam_000003.exr");
  EXPECT_EQ(sidecar["files"][0]["bytes"].get<std::uintmax_t>(), exr_bytes);
  EXPECT_EQ(std::filesystem::file_size(written[0]), exr_bytes);
  EXPECT_EQ(sidecar["files"][1]["bytes"].get<std::uintmax_t>(), std::filesystem::file_size(written[1]));
}

// Every preview the frame writes is deflated at the scene's level: the same pixels, other bytes.
TEST(FrameWriterTest, PreviewsFollowTheScenesPngCompression) {
  FrameImages images;
  images.width = 64;
  images.height = 48;
  for (std::size_t i = 0; i < images.pixel_count(); ++i) {
    const float x = static_cast<float>(i % 64), y = static_cast<float>(i / 64);
    images.range_m.push_back(500.0f + 3.0f * x + 0.5f * y);
    for (int c = 1; c <= 3; ++c) {
      images.visual_rgb.push_back(0.004f * (x + y) * static_cast<float>(c) / 3.0f);
    }
  }
  OutputConfig output;
  output.exr = false;
  output.sidecar = false;
  std::vector<std::vector<std::uintmax_t>> sizes;
  std::vector<std::vector<std::vector<float>>> pixels;
  for (const int level : {0, 9}) {
    output.png_compression = level;
    const auto directory = test::fresh_output_dir("frame_writer_png_level" + std::to_string(level));
    AtomicFileSet files;
    const auto written = write_frame(files, directory, "cam", 0, images, output);
    files.commit();
    ASSERT_EQ(written.size(), 2u);  // range and visual previews
    sizes.emplace_back();
    pixels.emplace_back();
    for (const auto& path : written) {
      sizes.back().push_back(std::filesystem::file_size(path));
      auto input = OIIO::ImageInput::open(path.string());
      ASSERT_TRUE(input);
      std::vector<float> read(static_cast<std::size_t>(input->spec().image_pixels()) *
                              input->spec().nchannels);
      ASSERT_TRUE(
          input->read_image(0, 0, 0, input->spec().nchannels, OIIO::TypeDesc::FLOAT, read.data()));
      pixels.back().push_back(std::move(read));
    }
  }
  for (std::size_t f = 0; f < 2; ++f) {
    EXPECT_EQ(pixels[0][f], pixels[1][f]) << "preview " << f;
    EXPECT_GT(sizes[0][f], 2 * sizes[1][f]) << "preview " << f;
  }
}

TEST(FrameWriterTest, StagedNamesInMessagesBecomeFinalNames) {
  AtomicFileSet files;
  const auto temporary = files.stage("/out/cam_000003.exr");
  EXPECT_EQ(AtomicFileSet::final_names("cannot write " + temporary.string() + ": disk full"),
            "cannot write /out/cam_000003.exr: disk full");
  EXPECT_THROW(files.staged_bytes("/out/cam_000003.exr"), RuntimeFailure) << "staged, not written";
  EXPECT_THROW(files.staged_bytes("/out/other.exr"), RuntimeFailure) << "not staged";
}

TEST(FrameWriterTest, FailedSetLeavesNothingBehind) {
  const auto directory = test::fresh_output_dir("frame_writer_atomic");
  {
    AtomicFileSet files;
    std::ofstream(files.stage(directory / "a.json")) << "{}";
    std::ofstream(files.stage(directory / "b.json")) << "{";
    // A failure before commit(): the set goes out of scope uncommitted.
  }
  EXPECT_EQ(files_in(directory), 0u);
  AtomicFileSet missing;
  missing.stage(directory / "never_written.exr");
  EXPECT_THROW(missing.commit(), RuntimeFailure);
  EXPECT_EQ(files_in(directory), 0u);
}

TEST(FrameWriterTest, RangeStatisticsSkipNaN) {
  const RangeStatistics statistics = range_statistics(sample_images(false));
  EXPECT_EQ(statistics.valid_pixels, 14u);
  EXPECT_DOUBLE_EQ(statistics.min_m, 100.0);
  EXPECT_DOUBLE_EQ(statistics.max_m, 114.0);
  EXPECT_NEAR(statistics.mean_m, (1605.0 - 107.0) / 14.0, 1e-9);  // 100 + ... + 114, less 107
}

TEST(ColormapTest, JetRunsBlueToRed) {
  const auto near = jet(0.0), middle = jet(0.5), far = jet(1.0), beyond = jet(7.0);
  EXPECT_FLOAT_EQ(near[2], 0.5f);
  EXPECT_FLOAT_EQ(near[0], 0.0f);
  EXPECT_FLOAT_EQ(middle[1], 1.0f);
  EXPECT_FLOAT_EQ(far[0], 0.5f);
  EXPECT_FLOAT_EQ(far[2], 0.0f);
  EXPECT_EQ(far, beyond);
}

TEST(FileNamesTest, SensorFrameAndSuffix) {
  EXPECT_EQ(frame_file_name("nadir", 0, kExrSuffix), "nadir_000000.exr");
  EXPECT_EQ(frame_file_name("a-b_c", 123456, kRangePngSuffix), "a-b_c_123456_range.png");
}

}  // namespace
}  // namespace littoral::output
