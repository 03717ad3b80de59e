// The IR previews' tone curves: monotone and invertible; on a coast-like image (a uniform sea,
// warmer and more varied land) the plateau equalisation gives both the sea's and the land's
// structure grey levels where the linear stretch leaves the sea one grey; a fixed range maps its
// two apparent temperatures to black and white; the PNG carries the legend bar.

#include "output/frame_writer.hpp"
#include "output/infrared_tone.hpp"
#include "radiometry/planck.hpp"
#include "support/test_paths.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace littoral::output {
namespace {

const radiometry::SpectralBand kLwir = radiometry::lwir_band();

double lwir(double temperature_k) {
  return radiometry::band_radiance(kLwir.lo_m, kLwir.hi_m, temperature_k);
}

// 70 % sea at 290 K +- 0.2 K, 30 % land at 305 K +- 3 K (a sunlit coast in the LWIR).
std::vector<float> coast() {
  std::mt19937 random(7);
  std::normal_distribution<double> sea(290.0, 0.2), land(305.0, 3.0);
  std::vector<float> radiance;
  for (int i = 0; i < 10000; ++i) radiance.push_back(static_cast<float>(lwir(i % 10 < 7 ? sea(random) : land(random))));
  return radiance;
}

// The grey spread (5th to 95th percentile) the curve gives one part of the image.
double spread(const InfraredTone& tone, const std::vector<float>& radiance, bool sea) {
  std::vector<double> greys;
  for (std::size_t i = 0; i < radiance.size(); ++i) {
    if ((i % 10 < 7) == sea) greys.push_back(tone.grey(radiance[i]));
  }
  std::sort(greys.begin(), greys.end());
  return greys[greys.size() * 95 / 100] - greys[greys.size() * 5 / 100];
}

TEST(InfraredToneTest, CurvesRiseAndInvert) {
  const std::vector<float> radiance = coast();
  for (const InfraredGain gain : {InfraredGain::kPlateau, InfraredGain::kLinear, InfraredGain::kFixed}) {
    const InfraredTone tone = InfraredTone::make(radiance, kLwir, {gain, 280.0, 320.0});
    double previous = -1.0;
    for (double t = 285.0; t <= 315.0; t += 0.5) {
      const double g = tone.grey(lwir(t));
      EXPECT_GE(g, previous) << t;
      previous = g;
      if (g > 0.0 && g < 1.0) {
        EXPECT_NEAR(tone.radiance_at(g), lwir(t), 1e-9 * lwir(t)) << t;
      }
    }
  }
}

TEST(InfraredToneTest, PlateauEqualisationShowsTheSeaAndTheLand) {
  const std::vector<float> radiance = coast();
  const InfraredTone linear = InfraredTone::make(radiance, kLwir, {InfraredGain::kLinear});
  const InfraredTone plateau = InfraredTone::make(radiance, kLwir, {InfraredGain::kPlateau});
  EXPECT_LT(spread(linear, radiance, true), 0.05);  // the sea: nearly one grey
  EXPECT_GT(spread(plateau, radiance, true), 0.15);
  EXPECT_GT(spread(plateau, radiance, false), 0.3);  // and the land keeps its range
  EXPECT_GT(spread(plateau, radiance, true), 4.0 * spread(linear, radiance, true));
}

TEST(InfraredToneTest, FixedRangeMapsItsTemperaturesToBlackAndWhite) {
  const InfraredTone tone = InfraredTone::make(coast(), kLwir, {InfraredGain::kFixed, 270.0, 320.0});
  EXPECT_DOUBLE_EQ(tone.grey(lwir(270.0)), 0.0);
  EXPECT_DOUBLE_EQ(tone.grey(lwir(320.0)), 1.0);
  EXPECT_NEAR(tone.temperature_at(0.0), 270.0, 1e-6);
  EXPECT_NEAR(tone.temperature_at(1.0), 320.0, 1e-6);
  EXPECT_GT(tone.temperature_at(0.5), 270.0);
  EXPECT_LT(tone.temperature_at(0.5), 320.0);
}

TEST(InfraredToneTest, RadiancePreviewCarriesALegendBar) {
  FrameImages images;
  images.width = 64;
  images.height = 64;
  const std::vector<float> all = coast();
  images.lwir.assign(all.begin(), all.begin() + 64 * 64);
  const auto path = test::fresh_output_dir("infrared_tone_png") / "lwir.png";
  write_radiance_png(path, images, images.lwir, kLwir);
  auto input = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(input);
  const int width = input->spec().width;
  EXPECT_EQ(width, 64 + kInfraredLegendWidth);
  EXPECT_EQ(input->spec().height, 64);
  std::vector<unsigned char> pixels(static_cast<std::size_t>(width) * 64 * input->spec().nchannels);
  ASSERT_TRUE(input->read_image(0, 0, 0, input->spec().nchannels, OIIO::TypeDesc::UINT8, pixels.data()));
  // The bar's column runs from black at the bottom to white at the top.
  const int column = 64 + 12, channels = input->spec().nchannels;
  const auto at = [&](int y) { return pixels[(static_cast<std::size_t>(y) * width + column) * channels]; };
  EXPECT_LT(at(57), 20);   // the bar's bottom row at this height
  EXPECT_GT(at(15), 230);  // and its top row
  for (int y = 16; y <= 57; ++y) EXPECT_LE(at(y), at(y - 1)) << y;
}

}  // namespace
}  // namespace littoral::output
