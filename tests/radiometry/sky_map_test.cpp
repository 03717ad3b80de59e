// Sky maps against closed forms: texel directions and lookups follow OpenGL's cube-map faces;
// the procedural IR sky has the scene's sky emissivity as its cosine-weighted mean, B(T_air) at
// the horizon and less overhead; a latitude-longitude image is resampled by direction (zenith
// at the top, north at the left edge, azimuth clockwise), and bad images are refused.

#include "radiometry/sky_map.hpp"

#include "core/error.hpp"

#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace littoral::radiometry {
namespace {

using ::testing::HasSubstr;

TEST(SkyMapTest, FacesFollowOpenGlCubeMapSelection) {
  // The centres of GL's faces +X, -X, +Y, -Y, +Z, -Z and their first texels' corners.
  const glm::dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const int n = 8;
  for (int k = 0; k < 6; ++k) {
    const glm::dvec3 centre = glm::normalize(SkyMap::texel_direction(k, n / 2, n / 2, n) +
                                             SkyMap::texel_direction(k, n / 2 - 1, n / 2 - 1, n));
    EXPECT_NEAR(glm::dot(centre, axes[k]), 1.0, 1e-12) << k;
  }
  // GL: on +Z, s grows with +x and t with -y; on +X, s with -z and t with -y.
  EXPECT_GT(SkyMap::texel_direction(4, n - 1, 0, n).x, 0.0);
  EXPECT_GT(SkyMap::texel_direction(4, 0, 0, n).y, 0.0);
  EXPECT_LT(SkyMap::texel_direction(0, n - 1, 0, n).z, 0.0);
  // A map of the direction itself reads back every direction at texel centres exactly.
  const SkyMap map = SkyMap::from_function(n, 3, [](const glm::dvec3& d, float* out) {
    for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(d[c]);
  });
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const glm::dvec3 d = SkyMap::texel_direction(k, i, j, n);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(map.at(d, c), d[c], 1e-6);
      }
    }
  }
}

TEST(SkyMapTest, ProceduralInfraredSkyHasItsHemisphericalMean) {
  const double air = 30.0;
  for (const double emissivity : {0.5, 0.75, 0.95}) {
    const SkyMap sky = procedural_infrared_sky(air, emissivity, 32);
    EXPECT_NEAR(sky.hemispherical_mean() / (emissivity * air), 1.0, 0.005) << emissivity;
    EXPECT_NEAR(sky.at({0.0, 1.0, 0.0}), air, 1e-3 * air);
    EXPECT_NEAR(sky.at({0.3, -1.0, -0.5}), air, 1e-6);  // below the horizon
    const double zenith = sky.at({0.0, 0.0, 1.0});
    EXPECT_LT(zenith, emissivity * air);
    EXPECT_GT(sky.at({0.0, std::cos(0.5), std::sin(0.5)}), sky.at({0.0, std::cos(1.0), std::sin(1.0)}));
  }
  EXPECT_NEAR(procedural_infrared_sky(air, 1.0, 8).at({0.0, 0.0, 1.0}), air, 1e-9);
}

TEST(SkyMapTest, LatitudeLongitudeImagesAreResampledByDirection) {
  const auto dir = std::filesystem::temp_directory_path() / "littoral_sky_test";
  std::filesystem::create_directories(dir);
  // Radiance 10 + 5 cos(zenith) + 2 sin(azimuth): east brighter than west.
  const int w = 256, h = 128;
  std::vector<float> pixels(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double zenith = (y + 0.5) / h * std::numbers::pi, azimuth = (x + 0.5) / w * 2.0 * std::numbers::pi;
      pixels[static_cast<std::size_t>(y) * w + x] = static_cast<float>(10.0 + 5.0 * std::cos(zenith) + 2.0 * std::sin(azimuth));
    }
  }
  const auto write = [&](const std::filesystem::path& path, int width, int height) {
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out && out->open(path.string(), OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
    out->close();
  };
  write(dir / "sky.exr", w, h);
  const SkyMap sky = SkyMap::from_lat_long(dir / "sky.exr", 32, 1);
  const auto expected = [](const glm::dvec3& d) {
    return 10.0 + 5.0 * d.z + 2.0 * std::sin(std::atan2(d.x, d.y));
  };
  for (const glm::dvec3 d : {glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0.2), glm::dvec3(0, 1, 0.7),
                             glm::dvec3(0.3, -0.4, 0.5), glm::dvec3(0, 0, 1), glm::dvec3(0.2, 0.1, -0.9)}) {
    EXPECT_NEAR(sky.at(glm::normalize(d)), expected(glm::normalize(d)), 0.25) << d.x << " " << d.y << " " << d.z;
  }
  write(dir / "square.exr", h, h);
  try {
    SkyMap::from_lat_long(dir / "square.exr", 32, 1);
    ADD_FAILURE() << "a square sky image was accepted";
  } catch (const DataError& error) {
    EXPECT_THAT(error.what(), HasSubstr("square.exr"));
    EXPECT_THAT(error.what(), HasSubstr("twice as wide as high"));
  }
  EXPECT_THROW(SkyMap::from_lat_long(dir / "none.exr", 32, 1), DataError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace littoral::radiometry
