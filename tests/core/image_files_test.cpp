// The image module: loaded on first use, a clear error when it is not there, and the codec's
// reads and writes round-trip.
#include "core/error.hpp"
#include "core/image_files.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace littoral::image_files {
namespace {

using ::testing::HasSubstr;

TEST(ImageFilesTest, AModuleThatCannotBeLoadedNamesEveryPlaceLookedIn) {
  try {
    load_codec({"/nonexistent/liblittoral_image_files.so", "libc.so.6"});
    FAIL() << "loaded a codec from nowhere";
  } catch (const RuntimeFailure& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/liblittoral_image_files.so: "));
    EXPECT_THAT(e.what(), HasSubstr("libc.so.6: no littoral_image_codec"));
    EXPECT_THAT(e.what(), HasSubstr("LITTORAL_IMAGE_MODULE"));
  }
}

TEST(ImageFilesTest, ExrAndPngRoundTrip) {
  const ImageCodec& codec = image_files::codec();
  EXPECT_FALSE(codec.library_version().empty());
  const auto dir = test::fresh_output_dir("image_files");
  const std::vector<float> pixels{0.0f, -1.5f, 2.25f, 1e6f, 0.125f, 3.0f};  // 3 x 1, 2 channels
  ExrImage exr{3, 1, {"range", "ladar.valid"}, {{"compression", "zip"}, {"littoral:note", "a test"}}, pixels.data()};
  std::string error;
  ASSERT_TRUE(codec.write_exr((dir / "a.exr").string(), exr, error)) << error;
  const ReadImage back = codec.read((dir / "a.exr").string());
  ASSERT_TRUE(back.opened && back.read) << back.error;
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 1);
  EXPECT_EQ(back.channel_names, exr.channel_names);
  EXPECT_FALSE(back.integer_encoded);
  EXPECT_EQ(back.pixels, pixels);

  const std::vector<float> grey{0.0f, 0.5f, 1.0f, 2.0f};  // 4 x 1, 1 channel
  ASSERT_TRUE(codec.write_8bit((dir / "g.png").string(), 4, 1, 1, grey.data(), 6, error)) << error;
  std::vector<std::uint8_t> bytes(4);
  codec.to_8bit(grey.data(), 4, 1, 1, bytes.data());
  EXPECT_EQ(bytes, (std::vector<std::uint8_t>{0, 128, 255, 255}));
  const ReadImage png = codec.read((dir / "g.png").string());
  ASSERT_TRUE(png.read) << png.error;
  EXPECT_TRUE(png.integer_encoded);
  ASSERT_EQ(png.pixels.size(), 4u);
  EXPECT_FLOAT_EQ(png.pixels[1], 128.0f / 255.0f);

  const ReadImage missing = codec.read((dir / "none.exr").string());
  EXPECT_FALSE(missing.opened);
  EXPECT_FALSE(missing.error.empty());
}

// The zlib level changes the bytes, never the pixels: stored (0) is larger than the raw pixels,
// and each stronger level is no larger than a weaker one.
TEST(ImageFilesTest, APngsCompressionLevelChangesItsSizeAndNotItsPixels) {
  const ImageCodec& codec = image_files::codec();
  const auto dir = test::fresh_output_dir("image_files_png_levels");
  constexpr int kSide = 96;
  std::vector<std::uint8_t> rgb(kSide * kSide * 3);
  for (int y = 0; y < kSide; ++y) {
    for (int x = 0; x < kSide; ++x) {
      std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * kSide + x) * 3];
      p[0] = static_cast<std::uint8_t>(x * 2);                           // a ramp
      p[1] = static_cast<std::uint8_t>((x / 8 + y / 8) % 2 ? 200 : 40);  // a checkerboard
      p[2] = static_cast<std::uint8_t>((x * 37 + y * 101) % 251);        // a busy pattern
    }
  }
  std::vector<std::uintmax_t> sizes;
  for (const int level : {0, 1, 6, 9}) {
    const auto path = dir / ("level" + std::to_string(level) + ".png");
    std::string error;
    ASSERT_TRUE(codec.write_8bit(path.string(), kSide, kSide, 3, rgb.data(), level, error))
        << error;
    const ReadImage back = codec.read(path.string());
    ASSERT_TRUE(back.read) << back.error;
    ASSERT_EQ(back.pixels.size(), rgb.size());
    for (std::size_t i = 0; i < rgb.size(); ++i) {
      ASSERT_EQ(std::lround(back.pixels[i] * 255.0f), rgb[i])
          << "level " << level << ", byte " << i;
    }
    sizes.push_back(std::filesystem::file_size(path));
  }
  EXPECT_GT(sizes[0], rgb.size());
  EXPECT_LT(sizes[1], sizes[0] / 2);
  EXPECT_LE(sizes[2], sizes[1]);
  EXPECT_LE(sizes[3], sizes[2]);
  EXPECT_LT(sizes[3], sizes[1]);
}

TEST(ImageFilesTest, TextIsDrawnIntoTheCallersPixels) {
  std::vector<float> rgb(64 * 24 * 3, 0.0f);
  const float white[3] = {1.0f, 1.0f, 1.0f};
  std::string error;
  ASSERT_TRUE(codec().render_text(rgb.data(), 64, 24, 3, 2, 18, "Ab", 16,
                                  "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", white, error))
      << error;
  int lit = 0;
  for (float v : rgb) lit += v > 0.5f;
  EXPECT_GT(lit, 20);
}

}  // namespace
}  // namespace littoral::image_files
