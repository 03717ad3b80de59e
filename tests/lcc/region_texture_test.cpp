#include "lcc/region_texture.hpp"

#include "core/error.hpp"

#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace littoral::lcc {
namespace {

using ::testing::HasSubstr;

std::vector<float> channel(const RegionImage& r, int c) {
  std::vector<float> out(static_cast<std::size_t>(r.size) * r.size);
  for (int y = 0; y < r.size; ++y) {
    for (int x = 0; x < r.size; ++x) out[static_cast<std::size_t>(y * r.size + x)] = r.at(x, y, c);
  }
  return out;
}

TEST(RegionTextureTest, NoiseRepeatsWithItsPeriodAndIsContinuous) {
  for (const int period : {1, 3, 8}) {
    for (double x = -2.3; x < 5.0; x += 0.37) {
      for (double y = -1.1; y < 4.0; y += 0.41) {
        EXPECT_NEAR(periodic_noise(x, y, period, 7), periodic_noise(x + period, y - 2 * period, period, 7), 1e-12);
        // Continuous across lattice lines: a small step moves the value a little.
        EXPECT_LT(std::abs(periodic_noise(x + 1e-6, y, period, 7) - periodic_noise(x, y, period, 7)), 1e-4);
        EXPECT_LE(std::abs(periodic_noise(x, y, period, 7)), 1.0 + 1e-9);
      }
    }
  }
  EXPECT_NE(periodic_noise(0.3, 0.4, 4, 1), periodic_noise(0.3, 0.4, 4, 2));
}

TEST(RegionTextureTest, NoiseWithItsGradientsDrawnOnceIsTheSameToTheLastBit) {
  for (const int period : {1, 3, 8, 64}) {
    const PeriodicNoise noise(period, 11);
    for (double x = -2.3; x < 70.0; x += 0.53) {
      for (double y = -1.1; y < 9.0; y += 0.47) ASSERT_EQ(noise(x, y), periodic_noise(x, y, period, 11)) << x << ", " << y;
    }
  }
}

// Every class's synthesized region: mean exactly 1 (RGB) and 0 (A), A in [-1, 1], non-negative
// albedo, contrast as the table says, seamless across the wrap, and deterministic.
TEST(RegionTextureTest, SynthesizedRegionsHaveTheTableMeansAndWrapSeamlessly) {
  const MaterialTable table = MaterialTable::builtin();
  const RegionOptions options{64, 64.0, 3};
  const std::vector<RegionImage> regions = build_regions(table, options, {});
  for (const MaterialProperties& m : table.all()) {
    const RegionImage& r = regions.at(static_cast<std::size_t>(m.material));
    ASSERT_EQ(r.size, 64);
    double mean[4] = {}, largest = 0.0;
    for (std::size_t p = 0; p < r.rgba.size(); ++p) mean[p % 4] += r.rgba[p];
    for (std::size_t p = 3; p < r.rgba.size(); p += 4) largest = std::max(largest, double(std::abs(r.rgba[p])));
    for (double& v : mean) v /= 64.0 * 64.0;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], 1.0, 1e-5) << lcc::material_info(m.material).name;
    EXPECT_NEAR(mean[3], 0.0, 1e-6);
    EXPECT_NEAR(largest, 1.0, 1e-6);
    for (std::size_t p = 0; p < r.rgba.size(); ++p) {
      if (p % 4 != 3) {
        EXPECT_GE(r.rgba[p], 0.0f);
        EXPECT_LE(r.rgba[p], 1.0 + m.texture_contrast + 1e-6);
      }
    }
    EXPECT_LT(seam_ratio(64, 64, channel(r, 3)), 1.5) << lcc::material_info(m.material).name;
  }
  const std::vector<RegionImage> again = build_regions(table, options, {});
  EXPECT_EQ(again[5].rgba, regions[5].rgba);
  EXPECT_NE(regions[5].rgba, regions[6].rgba);  // classes differ
}

TEST(RegionTextureTest, SeamRatioTellsACutOutFromATile) {
  const int w = 32;
  std::vector<float> ramp(w * w), wave(w * w);
  for (int y = 0; y < w; ++y) {
    for (int x = 0; x < w; ++x) {
      ramp[static_cast<std::size_t>(y * w + x)] = static_cast<float>(x);  // jumps by 31 at the wrap
      wave[static_cast<std::size_t>(y * w + x)] =
          static_cast<float>(std::sin(2.0 * std::numbers::pi * x / w) + std::cos(2.0 * std::numbers::pi * y / w));
    }
  }
  EXPECT_GT(seam_ratio(w, w, ramp), 10.0);
  EXPECT_LT(seam_ratio(w, w, wave), 1.2);
}

void write_png(const std::filesystem::path& path, int w, bool seamless) {
  std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * w * 3);
  for (int y = 0; y < w; ++y) {
    for (int x = 0; x < w; ++x) {
      const double t = seamless ? 0.5 + 0.4 * std::sin(2.0 * std::numbers::pi * 2 * x / w) * std::cos(2.0 * std::numbers::pi * y / w)
                                : static_cast<double>(x + y) / (2.0 * w);
      for (int c = 0; c < 3; ++c) {
        pixels[3 * static_cast<std::size_t>(y * w + x) + static_cast<std::size_t>(c)] =
            static_cast<unsigned char>(std::lround(255.0 * t * (0.6 + 0.2 * c)));
      }
    }
  }
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(path.string(), OIIO::ImageSpec(w, w, 3, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  out->close();
}

TEST(RegionTextureTest, UserImagesAreResampledNormalisedAndCheckedForSeams) {
  const auto dir = std::filesystem::temp_directory_path() / "littoral_region_test";
  std::filesystem::create_directories(dir);
  write_png(dir / "tile.png", 96, true);
  write_png(dir / "cut.png", 96, false);
  const RegionOptions options{32, 16.0, 1};
  const RegionImage r = region_from_image(dir / "tile.png", options);
  ASSERT_EQ(r.size, 32);
  double mean_r = 0.0, mean_a = 0.0;
  for (std::size_t p = 0; p < r.rgba.size(); p += 4) {
    mean_r += r.rgba[p];
    mean_a += r.rgba[p + 3];
  }
  EXPECT_NEAR(mean_r / (32 * 32), 1.0, 1e-5);
  EXPECT_NEAR(mean_a / (32 * 32), 0.0, 1e-6);
  // The pattern survives: two periods across, one down (troughs shallower than crests once the
  // sRGB pixels are decoded to linear).
  EXPECT_GT(r.at(4, 0, 3), 0.9f);
  EXPECT_LT(r.at(12, 0, 3), -0.4f);
  EXPECT_GT(r.at(20, 0, 3), 0.9f);
  try {
    region_from_image(dir / "cut.png", options);
    ADD_FAILURE() << "a non-tileable image was accepted";
  } catch (const DataError& error) {
    EXPECT_THAT(error.what(), HasSubstr("cut.png"));
    EXPECT_THAT(error.what(), HasSubstr("does not wrap seamlessly"));
  }
  EXPECT_THROW(region_from_image(dir / "missing.png", options), DataError);
  std::filesystem::remove_all(dir);
}

TEST(RegionTextureTest, OptionalTableColumnsDefaultAndAreRangeChecked) {
  const std::string header =
      "name,albedo_r,albedo_g,albedo_b,roughness,temperature_k,sun_heating_k,emissivity_mwir,"
      "emissivity_lwir,reflectance_1064,reflectance_1550,specular,shininess,texture_contrast\n";
  const MaterialTable builtin = MaterialTable::builtin();
  EXPECT_NEAR(builtin[lcc::Material::kBroadleafForest].texture_feature_m, 8.0, 1e-12);
  try {
    MaterialTable::parse(header + "sand,0.4,0.36,0.28,0.8,289,20,0.82,0.9,0.45,0.5,0.02,5,1.5\n", "t.csv");
    ADD_FAILURE();
  } catch (const DataError& error) {
    EXPECT_THAT(error.what(), HasSubstr("texture_contrast = '1.5'"));
  }
}

}  // namespace
}  // namespace littoral::lcc
