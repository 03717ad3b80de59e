// Land-cover splatting on the real Lanjaron DTM with its CORINE classes:
// class edges are blended and displaced by the boundary noise (only near boundaries), the
// regions vary near the sensor and filter to the class mean far from it, without shimmer under
// sub-pixel motion; with land_cover.anisotropy = 1 (trilinear) the range is the same, the
// classes nearly, and grazing pixels filter more of their tile; the IR and visual images follow
// each region's variation; user region images are used, and a region for an unknown class is
// refused naming the file and line.

#include "core/error.hpp"
#include "scene/scene_reader.hpp"
#include "data-prep/prep_fixtures.hpp"
#include "gl/context.hpp"
#include "output/frame_writer.hpp"
#include "render/frame_renderer.hpp"
#include "support/test_paths.hpp"

#include <OpenImageIO/imageio.h>
#include <epoxy/gl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <numbers>

namespace littoral::render {
namespace {

using ::testing::HasSubstr;

struct Stats {
  double sum = 0.0, sum2 = 0.0;
  int count = 0;
  void add(double v) { sum += v, sum2 += v * v, ++count; }
  double mean() const { return count ? sum / count : 0.0; }
  double stddev() const { return count > 1 ? std::sqrt(std::max(0.0, sum2 / count - mean() * mean())) : 0.0; }
};

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  Stats sa, sb;
  double cross = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sa.add(a[i]), sb.add(b[i]), cross += a[i] * b[i];
  const double n = static_cast<double>(a.size());
  return (cross / n - sa.mean() * sb.mean()) / (sa.stddev() * sb.stddev());
}

class LandCoverGLTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    package_ = new std::string(prep::test::prepare_lanjaron_with_land_cover("land_cover_package"));
  }
  static void TearDownTestSuite() { delete package_; }

  void SetUp() override { context_ = gl::create_headless_context(); }

  // Over the gentle orchards south-east of Lanjaron (olive groves, fruit trees and
  // sclerophyllous scrub, the package's densest class boundaries, on slopes of a few degrees;
  // ground 556 m above the ellipsoid): nadir from 1 km (4.5 m pixels, 5.5 pixels a 25 m cell),
  // or oblique from 120 m, 10 degrees down towards the sierra (ranges from 300 m to 10 km).
  Scene scene(bool oblique = false) const {
    Scene s = read_scene(test::data_dir() / "demo/lanjaron.toml");
    s.terrain = TerrainConfig{};
    s.terrain.package = *package_;
    SensorConfig sensor = s.sensors[1];
    sensor.width_px = 160;
    sensor.height_px = oblique ? 90 : 120;
    sensor.position = GeodeticPosition{36.9002, -3.4457, oblique ? 676.0 : 1560.0};
    if (oblique) {
      sensor.fov_x_deg = 60.0;
      sensor.attitude = {0.0, -10.0, 0.0};
    }
    s.sensors = {sensor};
    s.output.images = {ImageKind::kRange, ImageKind::kVisual};
    return s;
  }

  // The frame, and what the renderer records of it (`record`, if given).
  SensorFrame render(const Scene& s, world::RenderRecord* record = nullptr) const {
    const geo::SceneFrame frame(s.anchor);
    const Plan plan = plan_of(s);
    world::World world(s, plan);
    FrameRenderer renderer(world);
    renderer.keep_surface(true);
    if (record) *record = renderer.record();
    return renderer.render(s.sensors.front());
  }

  static std::string* package_;
  std::unique_ptr<gl::Context> context_;
};

std::string* LandCoverGLTest::package_ = nullptr;

int class_of(const output::FrameImages& im, std::size_t p) {
  return static_cast<int>(std::lround(im.surface[4 * p + 3]));
}

TEST_F(LandCoverGLTest, ClassEdgesAreBlendedAndDisplacedOnlyNearBoundaries) {
  Scene s = scene();
  const SensorFrame splat = render(s);
  s.land_cover.boundary_noise_cells = 0.0;
  const SensorFrame still = render(s);
  s.land_cover.splat = false;
  const SensorFrame hard = render(s);
  const output::FrameImages& a = splat.images;
  ASSERT_EQ(a.blend.size(), 4 * a.pixel_count());
  int land = 0, soft = 0, hard_soft = 0, moved = 0, moved_far = 0, unlike_hard = 0;
  const int w = a.width, h = a.height;
  const int reach = 12;  // pixels: two 25 m cells at 4.5 m a pixel
  const auto near_boundary = [&](int x, int y) {
    const int c = class_of(still.images, static_cast<std::size_t>(y * w + x));
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const int u = std::clamp(x + dx, 0, w - 1), v = std::clamp(y + dy, 0, h - 1);
        if (class_of(still.images, static_cast<std::size_t>(v * w + u)) != c) return true;
      }
    }
    return false;
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto p = static_cast<std::size_t>(y * w + x);
      if (std::isnan(a.range_m[p]) || class_of(a, p) == 255) continue;
      ++land;
      const float weight = a.blend[4 * p + 1];
      soft += weight > 0.05f && weight < 0.45f;
      hard_soft += hard.images.blend[4 * p + 1] != 0.0f;
      unlike_hard += class_of(a, p) != class_of(hard.images, p);
      if (class_of(a, p) != class_of(still.images, p)) {
        ++moved;
        moved_far += !near_boundary(x, y);
      }
    }
  }
  std::printf("%d land pixels: %d blended (weight 0.05-0.45), %d with another class than the hard "
              "edges', %d moved by the boundary noise (%d far from a boundary)\n",
              land, soft, unlike_hard, moved, moved_far);
  ASSERT_GT(land, w * h / 2);
  EXPECT_GT(soft, land / 100);
  EXPECT_LT(soft, land / 3);
  EXPECT_EQ(hard_soft, 0);  // splat off: one class a pixel
  EXPECT_GT(unlike_hard, land / 200);
  EXPECT_LT(unlike_hard, land / 4);
  EXPECT_GT(moved, land / 200);
  EXPECT_EQ(moved_far, 0);
  const std::filesystem::path out = test::output_dir("land_cover_images");
  output::write_visual_png(out / "nadir_splat_visual.png", a);
  output::write_visual_png(out / "nadir_hard_visual.png", hard.images);
}

TEST_F(LandCoverGLTest, RegionsVaryNearAndFilterToTheClassMeanFarWithoutShimmer) {
  Scene s = scene(true);
  s.land_cover.tile_m = 16.0;  // far pixels (over 2.5 km) see whole tiles
  const SensorFrame first = render(s);
  // A sideways step of a fifth of a far pixel.
  auto& position = std::get<GeodeticPosition>(s.sensors[0].position);
  position.lon_deg += 3.0 / (111320.0 * std::cos(position.lat_deg * std::numbers::pi / 180.0));
  const SensorFrame second = render(s);
  const double pixel_rad = s.sensors[0].fov_x_deg * std::numbers::pi / 180.0 / s.sensors[0].width_px;
  const double tile = s.land_cover.tile_m;
  Stats near, far, far_change;
  for (std::size_t p = 0; p < first.images.pixel_count(); ++p) {
    const float range = first.images.range_m[p];
    if (std::isnan(range) || class_of(first.images, p) == 255) continue;
    const double footprint = range * pixel_rad;
    const double v = first.images.blend[4 * p + 2];
    if (footprint < tile / 8) near.add(v);
    if (footprint > tile) {
      far.add(v);
      if (!std::isnan(second.images.range_m[p]) && class_of(second.images, p) == class_of(first.images, p)) {
        far_change.add(std::abs(second.images.blend[4 * p + 2] - v));
      }
    }
  }
  std::printf("region variation: near (footprint < %.0f m) sd %.3f over %d px; far (> %.0f m) mean "
              "%+.4f sd %.4f over %d px, mean change %.4f after a 3 m step\n",
              tile / 8, near.stddev(), near.count, tile, far.mean(), far.stddev(), far.count,
              far_change.mean());
  ASSERT_GT(near.count, 100);
  ASSERT_GT(far.count, 100);
  EXPECT_GT(near.stddev(), 0.15);
  EXPECT_LT(far.stddev(), 0.05);
  EXPECT_LT(std::abs(far.mean()), 0.02);
  EXPECT_LT(far_change.mean(), 0.02);
}

// Trilinear filtering chooses its mip level by a pixel's longer footprint axis, so at grazing
// incidence it averages more of the region than anisotropic filtering does: the variation
// there spreads less. Range does not depend on the filtering at all, and the classes only
// where the boundary noise, filtered too, moves a boundary across a pixel.
TEST_F(LandCoverGLTest, TrilinearFilteringKeepsTheGeometryAndBlursGrazingPixels) {
  float limit = 1.0f;
  if (epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic"))
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &limit);
  if (limit < 2.0f) GTEST_SKIP() << "this GL driver has no anisotropic filtering";
  Scene s = scene(true);
  ASSERT_EQ(s.land_cover.anisotropy, 8);
  world::RenderRecord sharp_record, trilinear_record;
  const SensorFrame sharp = render(s, &sharp_record);
  s.land_cover.anisotropy = 1;
  const SensorFrame trilinear = render(s, &trilinear_record);
  // The sidecars say how each was filtered.
  EXPECT_EQ(sharp_record.land_cover_anisotropy, std::min(8.0, static_cast<double>(limit)));
  EXPECT_EQ(trilinear_record.land_cover_anisotropy, 1.0);
  ASSERT_EQ(sharp.images.pixel_count(), trilinear.images.pixel_count());
  const double pixel_rad =
      s.sensors[0].fov_x_deg * std::numbers::pi / 180.0 / s.sensors[0].width_px;
  const double tile = s.land_cover.tile_m;
  Stats grazing_sharp, grazing_trilinear;
  int same_range = 0, other_class = 0, changed = 0;
  for (std::size_t p = 0; p < sharp.images.pixel_count(); ++p) {
    const float range = sharp.images.range_m[p];
    same_range += std::memcmp(&range, &trilinear.images.range_m[p], sizeof range) == 0 ? 1 : 0;
    other_class += class_of(sharp.images, p) != class_of(trilinear.images, p) ? 1 : 0;
    if (std::isnan(range) || class_of(sharp.images, p) == 255) continue;
    const double v = sharp.images.blend[4 * p + 2], w = trilinear.images.blend[4 * p + 2];
    if (std::abs(v - w) > 1e-3) ++changed;
    // Grazing: the pixel's footprint along the ground a few times its width, both within a tile.
    const double footprint = range * pixel_rad;
    if (footprint > tile / 32 && footprint < tile / 4)
      grazing_sharp.add(v), grazing_trilinear.add(w);
  }
  std::printf(
      "region variation at grazing pixels (%d): sd %.3f anisotropic (8), %.3f trilinear; "
      "%d pixels changed by more than 0.001, %d another class\n",
      grazing_sharp.count, grazing_sharp.stddev(), grazing_trilinear.stddev(), changed,
      other_class);
  EXPECT_EQ(same_range, static_cast<int>(sharp.images.pixel_count()));
  EXPECT_LT(other_class, static_cast<int>(sharp.images.pixel_count()) / 100);
  ASSERT_GT(grazing_sharp.count, 100);
  EXPECT_GT(changed, 100);
  EXPECT_LT(grazing_trilinear.stddev(), 0.9 * grazing_sharp.stddev());
}

TEST_F(LandCoverGLTest, InfraredAndVisualFollowTheRegionVariation) {
  Scene s = scene();
  s.output.images = {ImageKind::kRange, ImageKind::kLwir};  // no visual: variation-only regions
  const SensorFrame ir = render(s);
  s.output.images = {ImageKind::kRange, ImageKind::kVisual};
  const SensorFrame visual = render(s);
  const glm::dvec3 sun = sun_direction_enu(s.sun.azimuth_deg, s.sun.elevation_deg);
  std::map<int, std::vector<std::size_t>> flat;  // unblended, under 5 degrees, by class
  for (std::size_t p = 0; p < ir.images.pixel_count(); ++p) {
    if (std::isnan(ir.images.range_m[p]) || ir.images.blend[4 * p + 1] > 0.01f ||
        ir.images.surface[4 * p + 2] < 0.996f) {
      continue;
    }
    flat[class_of(ir.images, p)].push_back(p);
  }
  int checked = 0, checked_visual = 0;
  for (const auto& [code, pixels] : flat) {
    if (pixels.size() < 100 || code == 255) continue;
    std::vector<double> v, lwir, v_visual, luminance;
    for (const std::size_t p : pixels) {
      v.push_back(ir.images.blend[4 * p + 2]);
      lwir.push_back(ir.images.lwir[p]);
      if (class_of(visual.images, p) == code && visual.images.blend[4 * p + 1] <= 0.01f) {
        v_visual.push_back(visual.images.blend[4 * p + 2]);
        // The albedo: green over the shader's sun-and-sky shading (haze is the same affine map
        // for every pixel 1 km down, which a correlation ignores).
        const float* n = &visual.images.surface[4 * p];
        const double shading = std::max(0.0, n[0] * sun.x + n[1] * sun.y + n[2] * sun.z) +
                               0.25 * (0.5 + 0.5 * n[2]);
        luminance.push_back(visual.images.visual_rgb[3 * p + 1] / shading);
      }
    }
    Stats spread;
    for (const double x : v) spread.add(x);
    const double r_ir = correlation(v, lwir), r_visual = correlation(v_visual, luminance);
    std::printf("%-18s %4zu flat px: sd(v) %.3f, corr(v, LWIR) %.4f, corr(v, green albedo) %.3f\n",
                std::string(lcc::material_info(static_cast<lcc::Material>(code)).name).c_str(),
                pixels.size(), spread.stddev(), r_ir, r_visual);
    EXPECT_GT(r_ir, 0.99);  // LWIR: the variation is the temperature's, slopes under 5 deg
    // Visual: the albedo's, with the second (hue) field on top, which dominates where the
    // pixel filters v away (features smaller than the 4.5 m pixel).
    if (spread.stddev() > 0.05) {
      EXPECT_GT(r_visual, 0.8);
      ++checked_visual;
    }
    ++checked;
  }
  EXPECT_GE(checked, 2);
  EXPECT_GE(checked_visual, 1);
}

void write_stripes(const std::filesystem::path& path) {
  const int size = 64;
  std::vector<unsigned char> pixels(static_cast<std::size_t>(size) * size * 3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double t = 0.5 + 0.45 * std::sin(2.0 * std::numbers::pi * 4.0 * x / size);
      for (int c = 0; c < 3; ++c) pixels[3 * static_cast<std::size_t>(y * size + x) + static_cast<std::size_t>(c)] = static_cast<unsigned char>(255.0 * t);
    }
  }
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out && out->open(path.string(), OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  out->close();
}

TEST_F(LandCoverGLTest, UserRegionImagesAreDrawnAndUnknownClassesRefused) {
  const std::filesystem::path image = test::output_dir("land_cover_images") / "stripes.png";
  write_stripes(image);
  Scene s = scene();
  const SensorFrame synthesized = render(s);
  // Every class the view holds gets the stripes.
  std::map<int, int> classes;
  for (std::size_t p = 0; p < synthesized.images.pixel_count(); ++p) ++classes[class_of(synthesized.images, p)];
  for (const auto& [code, count] : classes) {
    if (code == 255) continue;
    s.land_cover.regions.push_back(
        {std::string(lcc::material_info(static_cast<lcc::Material>(code)).name), image.string(), 1});
  }
  const SensorFrame striped = render(s);
  std::size_t differ = 0;
  for (std::size_t p = 0; p < striped.images.pixel_count(); ++p) {
    differ += std::abs(striped.images.blend[4 * p + 2] - synthesized.images.blend[4 * p + 2]) > 0.1f;
  }
  EXPECT_GT(differ, striped.images.pixel_count() / 4);
  s.land_cover.regions = {{"shrubs", image.string(), 17}};
  s.source_file = "/scenes/coast.toml";
  try {
    render(s);
    ADD_FAILURE() << "an unknown class was accepted";
  } catch (const SceneError& error) {
    EXPECT_THAT(error.what(), HasSubstr("/scenes/coast.toml:17"));
    EXPECT_THAT(error.what(), HasSubstr("'shrubs'"));
    EXPECT_THAT(error.what(), HasSubstr("shrubland"));
  }
}

// A user's visual sky map: the sky pixels show it instead of the gradient.
TEST_F(LandCoverGLTest, UserSkyMapIsSeenAboveTheHorizon) {
  const std::filesystem::path path = test::output_dir("land_cover_images") / "red_sky.exr";
  {
    const int w = 64, h = 32;
    std::vector<float> pixels(static_cast<std::size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const bool above = y < h / 2;
        float* p = &pixels[3 * (static_cast<std::size_t>(y) * w + x)];
        p[0] = above ? 0.9f : 0.0f, p[1] = 0.1f, p[2] = above ? 0.1f : 0.9f;
      }
    }
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out && out->open(path.string(), OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
    out->close();
  }
  Scene s = scene(true);
  s.sensors[0].attitude.pitch_deg = 10.0;  // over the sierra
  const SensorFrame gradient = render(s);
  s.sky.visual_map = path.string();
  const SensorFrame red = render(s);
  int sky = 0;
  for (std::size_t p = 0; p < static_cast<std::size_t>(red.images.width); ++p) {  // the top row
    if (!std::isnan(red.images.range_m[p])) continue;
    ++sky;
    EXPECT_NEAR(red.images.visual_rgb[3 * p], 0.9f, 0.01f);
    EXPECT_NEAR(red.images.visual_rgb[3 * p + 2], 0.1f, 0.01f);
    EXPECT_GT(gradient.images.visual_rgb[3 * p + 2], gradient.images.visual_rgb[3 * p]);  // blue
  }
  EXPECT_GT(sky, red.images.width / 2);
  // The land is unchanged.
  std::size_t land = 0, land_changed = 0;
  for (std::size_t p = 0; p < red.images.pixel_count(); ++p) {
    if (std::isnan(red.images.range_m[p])) continue;
    ++land;
    land_changed += red.images.visual_rgb[3 * p] != gradient.images.visual_rgb[3 * p];
  }
  EXPECT_GT(land, red.images.pixel_count() / 4);
  EXPECT_EQ(land_changed, 0u);
}

}  // namespace
}  // namespace littoral::render
