// The clipmap renderer against the reference renderer on the demo scene over the real Lanjarón
// DTM: range images pixel by pixel (RMS and worst difference, share over 1 m), no holes where
// the reference sees terrain, a grazing view with no background through the terrain, and the
// narrow ladar through levels centred on its footprint.

#include "scene/scene_reader.hpp"
#include "data-prep/prep_fixtures.hpp"
#include "gl/context.hpp"
#include "output/frame_writer.hpp"
#include "render/clipmap_renderer.hpp"
#include "render/frame_renderer.hpp"
#include "support/image_checks.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace littoral::render {
namespace {

struct Comparison {
  double rms_m = 0.0;
  double max_m = 0.0;
  double over_1m_share = 0.0;
  std::size_t both = 0;
  std::size_t holes = 0;   // the reference sees terrain, the clipmap does not
  int first_level = 0;
  std::size_t triangles = 0;
  double normal_median_deg = 0.0;  // the angle between the two surface normals, where both see
  double normal_p95_deg = 0.0;     // terrain
  bool on_footprint = false;       // the clipmap's levels centred on the footprint
};

// The median and 95th percentile of the angle between the two G-buffers' normals.
void compare_normals(const output::FrameImages& reference, const output::FrameImages& clipmap,
                     Comparison& c) {
  std::vector<double> angles;
  for (std::size_t k = 0; k < reference.range_m.size(); ++k) {
    if (std::isnan(reference.range_m[k]) || std::isnan(clipmap.range_m[k])) continue;
    double dot = 0.0;
    for (std::size_t i = 0; i < 3; ++i) dot += double{reference.surface[4 * k + i]} * clipmap.surface[4 * k + i];
    angles.push_back(std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / std::numbers::pi);
  }
  if (angles.empty()) return;
  std::sort(angles.begin(), angles.end());
  c.normal_median_deg = angles[angles.size() / 2];
  c.normal_p95_deg = angles[angles.size() * 95 / 100];
}

Comparison compare(const output::FrameImages& reference, const output::FrameImages& clipmap) {
  Comparison c;
  double sum = 0.0;
  std::size_t over = 0;
  for (std::size_t k = 0; k < reference.range_m.size(); ++k) {
    const float r = reference.range_m[k], m = clipmap.range_m[k];
    if (std::isnan(r)) continue;
    if (std::isnan(m)) {
      ++c.holes;
      continue;
    }
    const double d = std::abs(double{m} - double{r});
    sum += d * d;
    c.max_m = std::max(c.max_m, d);
    over += d > 1.0;
    ++c.both;
  }
  c.rms_m = c.both ? std::sqrt(sum / static_cast<double>(c.both)) : 0.0;
  c.over_1m_share = c.both ? static_cast<double>(over) / static_cast<double>(c.both) : 0.0;
  return c;
}

class ClipmapRendererGLTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto options = prep::test::options_for("clipmap_render", {prep::test::lanjaron_dem()},
                                           prep::test::lanjaron_anchor());
    prep::test::run_quietly(options);
    package_ = new package::TerrainPackage(package::TerrainPackage::open(options.out.string()));
  }
  static void TearDownTestSuite() { delete package_; }
  void SetUp() override {
    context_ = gl::create_headless_context();
    scene_ = read_scene(test::data_dir() / "demo/lanjaron.toml");
    scene_.render.terrain = TerrainRenderer::kReference;
    for (SensorConfig& sensor : scene_.sensors) {
      sensor.width_px = 160;
      sensor.height_px = 120;
    }
    // The reference meshes exactly the package's full-resolution grid, so that the comparison
    // measures the clipmap's level of detail and nothing else.
    const auto& extent = package_->manifest().document.at("grid").at("extent_local_m");
    scene_.terrain.window = LocalWindow{extent.at("x_min").get<double>(), extent.at("y_min").get<double>(),
                                        extent.at("x_max").get<double>(), extent.at("y_max").get<double>()};
    scene_.terrain.resolution_m = package_->manifest().geotransform[1];
    frame_ = std::make_unique<geo::SceneFrame>(scene_.anchor);
    plan_ = std::make_unique<Plan>(plan_of(scene_));
    world_ = std::make_unique<world::World>(scene_, *plan_);
  }

  // Every level drawn unless told otherwise (ClipmapRenderer::set_level_drop).
  // The levels centred on the viewer alone unless `footprint` (clipmap/level_focus.hpp).
  Comparison render_both(const SensorConfig& sensor, int n, int levels,
                         LevelDrop drop = LevelDrop::kNone, bool footprint = false) {
    FrameRenderer reference(*world_);
    reference.keep_surface(true);
    const SensorFrame truth = reference.render(sensor);
    ClipmapRenderer clipmap(*package_, *frame_, n, levels, true);
    clipmap.set_level_drop(drop);
    clipmap.set_footprint_focus(footprint);
    SensorView view{geo::intrinsics_of(sensor), truth.pose, sensor.near_m, sensor.max_range_m};
    view.read_surface = true;
    const output::FrameImages images = clipmap.render(view, Lighting{});
    Comparison c = compare(truth.images, images);
    compare_normals(truth.images, images, c);
    const auto dir = test::output_dir("clipmap_render");
    output::write_visual_png(dir / (sensor.name + "_clipmap_visual.png"), images);
    output::write_visual_png(dir / (sensor.name + "_reference_visual.png"), truth.images);
    output::write_range_png(dir / (sensor.name + "_clipmap_range.png"), images, 0.0, 25000.0);
    output::write_range_png(dir / (sensor.name + "_reference_range.png"), truth.images, 0.0, 25000.0);
    RecordProperty(sensor.name + "_n" + std::to_string(n) + "_rms_m", std::to_string(c.rms_m));
    RecordProperty(sensor.name + "_n" + std::to_string(n) + "_max_m", std::to_string(c.max_m));
    std::printf("%s n=%d levels=%d drop rule %d: range RMS %.3f m, max %.3f m, >1 m %.4f, holes %zu "
                "of %zu, clipmap %zu triangles from level %d; normals off by %.2f deg (median), "
                "%.2f (p95)\n", sensor.name.c_str(), n, levels,
                static_cast<int>(drop), c.rms_m, c.max_m, c.over_1m_share, c.holes, c.both + c.holes,
                clipmap.last_timings().triangles, clipmap.last_timings().first_level,
                c.normal_median_deg, c.normal_p95_deg);
    c.first_level = clipmap.last_timings().first_level;
    c.triangles = clipmap.last_timings().triangles;
    c.on_footprint = clipmap.last_timings().on_footprint;
    return c;
  }

  static package::TerrainPackage* package_;
  std::unique_ptr<gl::Context> context_;
  Scene scene_;
  std::unique_ptr<geo::SceneFrame> frame_;
  std::unique_ptr<Plan> plan_;
  std::unique_ptr<world::World> world_;
};
package::TerrainPackage* ClipmapRendererGLTest::package_ = nullptr;

// Level 0 is the package's full-resolution grid, which the reference meshes too: seen from
// above, the two surfaces agree to float precision, and so do their normals but for the
// interpolation (the normal map bilinear, the reference's vertex normals across triangles).
TEST_F(ClipmapRendererGLTest, NadirRangesMatchTheReference) {
  const Comparison c = render_both(scene_.sensors.at(1), 255, 3);
  EXPECT_GT(c.both, 15000u);
  EXPECT_EQ(c.holes, 0u);
  EXPECT_LT(c.rms_m, 0.01);
  EXPECT_LT(c.max_m, 0.05);
  EXPECT_LT(c.normal_median_deg, 0.4);
  EXPECT_LT(c.normal_p95_deg, 2.5);
}

// With n = 63 the view holds four level boundaries and their transition bands, where geometry
// and normal map blend towards the coarser level's: the normals stay continuous and close to
// the reference's.
TEST_F(ClipmapRendererGLTest, NormalsBlendAcrossLevelBoundaries) {
  const Comparison c = render_both(scene_.sensors.at(1), 63, 5);
  EXPECT_EQ(c.holes, 0u);
  EXPECT_LT(c.normal_median_deg, 1.0);
  EXPECT_LT(c.normal_p95_deg, 5.0);
}

// Looking across the whole DTM, the coarser level's detail shows at the far ridges only.
TEST_F(ClipmapRendererGLTest, ObliqueRangesMatchTheReferenceButForFarDetail) {
  const Comparison c = render_both(scene_.sensors.at(0), 1023, 2);
  EXPECT_GT(c.both, 14000u);
  EXPECT_LE(c.holes, c.both / 1000);
  EXPECT_LT(c.over_1m_share, 0.06);
}

// The demo's ladar sees 8 degrees of the slopes above Lanjarón 6 km away: levels centred on it
// show them through coarser levels (RMS 29 m, 86 % of pixels over 1 m off when measured),
// levels centred on its footprint through the package's own cells, as the reference meshes
// them. The wide oblique camera keeps its levels on itself.
TEST_F(ClipmapRendererGLTest, ANarrowFieldLookingFarIsDrawnThroughLevelsOnItsFootprint) {
  const SensorConfig& ladar = scene_.sensors.at(2);
  const Comparison viewer = render_both(ladar, 255, 6, LevelDrop::kPixel, false);
  const Comparison footprint = render_both(ladar, 255, 6, LevelDrop::kPixel, true);
  EXPECT_FALSE(viewer.on_footprint);
  EXPECT_GT(viewer.over_1m_share, 0.5);
  ASSERT_TRUE(footprint.on_footprint);
  EXPECT_GT(footprint.both, 19000u);
  EXPECT_EQ(footprint.holes, 0u);
  EXPECT_LT(footprint.rms_m, 0.01);
  EXPECT_LT(footprint.max_m, 0.05);
  EXPECT_FALSE(render_both(scene_.sensors.at(0), 255, 6, LevelDrop::kPixel, true).on_footprint);
}

// The demo's wide camera and its narrow ladar in one clipmap frame renderer: the ladar draws
// through a level set of its own, centred on its footprint, so the second round of frames
// uploads nothing (one shared set would refill every level for each sensor), and its image is
// the one it draws alone.
TEST_F(ClipmapRendererGLTest, SensorsCentredApartKeepTheirOwnLevels) {
  Scene scene;
  scene.name = "centres";
  scene.anchor = scene_.anchor;
  scene.terrain.package = package_->location();
  scene.output.images = {ImageKind::kRange};
  scene.sensors = {scene_.sensors.at(0), scene_.sensors.at(2)};
  for (SensorConfig& sensor : scene.sensors) sensor.ladar.reset();
  const Plan plan = plan_of(scene);
  world::World world(scene, plan);
  FrameRenderer both(world);
  for (int round = 0; round < 2; ++round) {
    const SensorFrame camera = both.render(scene.sensors[0]);
    const SensorFrame ladar = both.render(scene.sensors[1]);
    EXPECT_FALSE(camera.clipmap.on_footprint);
    EXPECT_TRUE(ladar.clipmap.on_footprint);
    if (round == 0) continue;
    EXPECT_EQ(camera.clipmap.texels_uploaded, 0u);
    EXPECT_EQ(ladar.clipmap.texels_uploaded, 0u);
    FrameRenderer alone(world);
    const SensorFrame reference = alone.render(scene.sensors[1]);
    EXPECT_EQ(reference.images.range_m, ladar.images.range_m);
  }
}

TEST_F(ClipmapRendererGLTest, GrazingViewAcrossSteepTerrainShowsNoBackgroundThroughIt) {
  SensorConfig sensor = scene_.sensors.at(0);
  sensor.attitude.pitch_deg = -1.5;   // nearly level, 2300 m up, across the Sierra Nevada flank
  FrameRenderer reference(*world_);
  const SensorFrame truth = reference.render(sensor);
  ClipmapRenderer clipmap(*package_, *frame_, 127, 5, false);
  const SensorView view{geo::intrinsics_of(sensor), truth.pose, sensor.near_m, sensor.max_range_m};
  const output::FrameImages images = clipmap.render(view, Lighting{});
  EXPECT_EQ(test::see_through_pixels(truth.images), 0u);
  EXPECT_EQ(test::see_through_pixels(images), 0u);
  EXPECT_LE(compare(truth.images, images).holes, images.range_m.size() / 500);
}

// Toroidal updates after a move give the same image as filling every level afresh there.
TEST_F(ClipmapRendererGLTest, ToroidalUpdatesDrawTheSameAsAFreshFill) {
  SensorConfig sensor = scene_.sensors.at(1);
  FrameRenderer reference(*world_);
  const SensorFrame before = reference.render(sensor);
  auto& position = std::get<GeodeticPosition>(sensor.position);
  position.lat_deg += 0.004;   // about 440 m north and 270 m east
  position.lon_deg += 0.003;
  const SensorFrame after = reference.render(sensor);
  const auto view_of = [&](const SensorFrame& f) {
    return SensorView{geo::intrinsics_of(sensor), f.pose, sensor.near_m, sensor.max_range_m};
  };
  ClipmapRenderer moving(*package_, *frame_, 63, 4, false);
  moving.render(view_of(before), Lighting{});
  const output::FrameImages moved = moving.render(view_of(after), Lighting{});
  EXPECT_LT(moving.last_timings().texels_uploaded, 4u * 63 * 63);
  ClipmapRenderer fresh(*package_, *frame_, 63, 4, false);
  const output::FrameImages filled = fresh.render(view_of(after), Lighting{});
  ASSERT_EQ(moved.range_m.size(), filled.range_m.size());
  EXPECT_EQ(0, std::memcmp(moved.range_m.data(), filled.range_m.data(),
                           moved.range_m.size() * sizeof(float)));
}

// Streamed levels: the first frame has only the coarsest level (read in place) and no hole
// where the complete render has terrain; once the I/O threads have caught up, the streamed
// renderer draws the complete image bit for bit, after a move too.
TEST_F(ClipmapRendererGLTest, StreamingLowersDetailFirstThenDrawsTheCompleteImage) {
  SensorConfig sensor = scene_.sensors.at(1);
  FrameRenderer reference(*world_);
  const SensorFrame before = reference.render(sensor);
  auto& position = std::get<GeodeticPosition>(sensor.position);
  position.lat_deg += 0.004;
  const SensorFrame after = reference.render(sensor);
  const auto view_of = [&](const SensorFrame& f) {
    return SensorView{geo::intrinsics_of(sensor), f.pose, sensor.near_m, sensor.max_range_m};
  };
  ClipmapRenderer complete(*package_, *frame_, 63, 4, false);
  complete.set_level_drop(LevelDrop::kNone);
  ClipmapRenderer streamed(*package_, *frame_, 63, 4, false);
  streamed.set_level_drop(LevelDrop::kNone);
  clipmap::StreamOptions options;
  options.read_delay_ms = 30.0;   // the first frame cannot have the finer levels
  streamed.enable_streaming(options);
  const output::FrameImages first = streamed.render(view_of(before), Lighting{});
  EXPECT_EQ(streamed.last_timings().first_level, 3);
  EXPECT_TRUE(streamed.last_timings().detail_lowered);
  const output::FrameImages truth = complete.render(view_of(before), Lighting{});
  EXPECT_EQ(compare(truth, first).holes, 0u);
  for (const SensorFrame* f : {&before, &after}) {
    const output::FrameImages expected = complete.render(view_of(*f), Lighting{});
    streamed.render(view_of(*f), Lighting{});   // posts the targets
    ASSERT_TRUE(streamed.streamer()->wait_idle(std::chrono::seconds(30)));
    const output::FrameImages got = streamed.render(view_of(*f), Lighting{});
    EXPECT_EQ(streamed.last_timings().first_level, 0);
    EXPECT_FALSE(streamed.last_timings().detail_lowered);
    ASSERT_EQ(got.range_m.size(), expected.range_m.size());
    EXPECT_EQ(0, std::memcmp(got.range_m.data(), expected.range_m.data(),
                             got.range_m.size() * sizeof(float)));
  }
  EXPECT_EQ(streamed.streamer()->counters().blocking_fills, 1u);
}

// High above the terrain finer levels are dropped. Losasso & Hoppe's extent rule drops the
// 25 m level at nadir ~3 km above the DTM (2.5 h ~ 7.5 km > its 6.35 km): a coarser, hole-free
// surface. The pixel rule keeps it (a pixel of these 160-pixel test images is 13 m there) and
// the image stays exact; from 60 km up (a pixel ~ 260 m) it draws from the 200 m level on.
TEST_F(ClipmapRendererGLTest, HighViewerDropsFinerLevelsWithoutHoles) {
  const SensorConfig& nadir = scene_.sensors.at(1);
  const Comparison all = render_both(nadir, 255, 5);
  const Comparison extent = render_both(nadir, 255, 5, LevelDrop::kExtent);
  const Comparison pixel = render_both(nadir, 255, 5, LevelDrop::kPixel);
  EXPECT_EQ(all.first_level, 0);
  EXPECT_EQ(extent.first_level, 1);
  EXPECT_LE(extent.triangles, all.triangles);
  EXPECT_EQ(extent.holes, 0u);
  EXPECT_LT(extent.rms_m, 5.0);  // 50 m cells on Sierra Nevada slopes
  // Level 1's normal map comes from the 25 m data: the normals stay as close to the reference's
  // as level 0's (a map from level 1's own 50 m data: 2.9 degrees median, 11.6 p95).
  EXPECT_LT(extent.normal_median_deg, 0.5);
  EXPECT_LT(extent.normal_p95_deg, 3.0);
  EXPECT_EQ(pixel.first_level, 0);
  EXPECT_LT(pixel.max_m, 0.05);
  SensorConfig high = nadir;
  std::get<GeodeticPosition>(high.position).height_m = 60000.0;
  const Comparison far = render_both(high, 255, 6, LevelDrop::kPixel);
  EXPECT_EQ(far.first_level, 3);
  // Only along the DTM's edge, where a 200 m cell reaches past the data, is there no range.
  EXPECT_LT(far.holes, far.both / 50);
}

// Coming down again, the dropped level is refilled whole: the same image as a fresh renderer.
TEST_F(ClipmapRendererGLTest, DescendingRefillsDroppedLevels) {
  SensorConfig high = scene_.sensors.at(1), low = high;
  std::get<GeodeticPosition>(low.position).height_m = 2400.0;
  FrameRenderer reference(*world_);
  const auto view_of = [&](const SensorConfig& sensor) {
    return SensorView{geo::intrinsics_of(sensor), reference.render(sensor).pose, sensor.near_m,
                      sensor.max_range_m};
  };
  ClipmapRenderer moving(*package_, *frame_, 63, 6, false);
  moving.set_level_drop(LevelDrop::kExtent);
  moving.render(view_of(high), Lighting{});
  const int high_first = moving.last_timings().first_level;
  const output::FrameImages descended = moving.render(view_of(low), Lighting{});
  EXPECT_LT(moving.last_timings().first_level, high_first);
  ClipmapRenderer fresh(*package_, *frame_, 63, 6, false);
  fresh.set_level_drop(LevelDrop::kExtent);
  const output::FrameImages filled = fresh.render(view_of(low), Lighting{});
  ASSERT_EQ(descended.range_m.size(), filled.range_m.size());
  EXPECT_EQ(0, std::memcmp(descended.range_m.data(), filled.range_m.data(),
                           filled.range_m.size() * sizeof(float)));
}

// With a land-cover package the clipmap streams the class layer into its own texture array (the
// nearest package cell at each vertex, as clipmap::LevelStore gives it) and the visual image
// takes the material table's albedo per class.
TEST_F(ClipmapRendererGLTest, ClassLayerReachesTheGpuAndColoursTheVisualImage) {
  auto options = prep::test::options_for("clipmap_classes", {prep::test::lanjaron_dem()},
                                         prep::test::lanjaron_anchor());
  options.lcc = prep::test::lanjaron_clc();
  options.legend = "corine";
  prep::test::run_quietly(options);
  const auto with_lcc = package::TerrainPackage::open(options.out.string());
  const SensorConfig& sensor = scene_.sensors.at(1);
  FrameRenderer reference(*world_);
  const SensorView view{geo::intrinsics_of(sensor), reference.render(sensor).pose, sensor.near_m,
                        sensor.max_range_m};
  const int n = 63;
  ClipmapRenderer coloured(with_lcc, *frame_, n, 3, true);
  coloured.set_level_drop(LevelDrop::kNone);
  const output::FrameImages a = coloured.render(view, Lighting{});
  ASSERT_NE(coloured.class_texture(), 0u);
  std::vector<std::uint8_t> gpu(static_cast<std::size_t>(n) * n);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureSubImage(coloured.class_texture(), 0, 0, 0, 0, n, n, 1, GL_RED_INTEGER,
                       GL_UNSIGNED_BYTE, static_cast<GLsizei>(gpu.size()), gpu.data());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  // The same level 0 on the CPU: texel (i, j) holds the vertex congruent to it modulo n.
  clipmap::ClipmapLayout layout(n, 3);
  clipmap::LevelStore store(with_lcc, *frame_, layout);
  const LocalPosition map = frame_->to_local(frame_->enu_to_geodetic(view.pose.position_enu));
  store.update(map.x_m, map.y_m);
  const clipmap::Int2 o = store.origin(0);
  const auto wrap = [n](std::int64_t v) { return static_cast<int>(((v % n) + n) % n); };
  int mismatches = 0, classed = 0;
  for (std::int64_t y = o.y; y < o.y + n; ++y) {
    for (std::int64_t x = o.x; x < o.x + n; ++x) {
      const std::uint8_t expected = store.class_at(0, x, y);
      mismatches += gpu[static_cast<std::size_t>(wrap(y)) * n + wrap(x)] != expected;
      classed += expected != lcc::kNoMaterial;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(classed, n * n / 2);
  ClipmapRenderer plain(*package_, *frame_, n, 3, true);
  EXPECT_EQ(plain.class_texture(), 0u);
  plain.set_level_drop(LevelDrop::kNone);
  const output::FrameImages b = plain.render(view, Lighting{});
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.visual_rgb.size(); k += 3) differ += a.visual_rgb[k] != b.visual_rgb[k];
  EXPECT_GT(differ, a.visual_rgb.size() / 3 / 2) << "the class albedo colours most pixels";
  EXPECT_EQ(0, std::memcmp(a.range_m.data(), b.range_m.data(), a.range_m.size() * sizeof(float)));
  output::write_visual_png(test::output_dir("clipmap_render") / "nadir_classes_visual.png", a);
}

// Culling skips regions outside the view and changes no pixel.
TEST_F(ClipmapRendererGLTest, CullingDropsRegionsButNoPixel) {
  const SensorConfig& sensor = scene_.sensors.at(0);  // oblique: much of the ring is behind
  FrameRenderer reference(*world_);
  const SensorFrame truth = reference.render(sensor);
  const SensorView view{geo::intrinsics_of(sensor), truth.pose, sensor.near_m, sensor.max_range_m};
  ClipmapRenderer culled(*package_, *frame_, 255, 4, true);
  const output::FrameImages a = culled.render(view, Lighting{});
  ClipmapRenderer all(*package_, *frame_, 255, 4, true);
  all.set_culling(false);
  const output::FrameImages b = all.render(view, Lighting{});
  EXPECT_GT(culled.last_timings().regions_culled, culled.last_timings().regions_drawn / 2);
  EXPECT_LT(culled.last_timings().triangles, all.last_timings().triangles * 2 / 3);
  EXPECT_EQ(all.last_timings().regions_culled, 0u);
  ASSERT_EQ(a.range_m.size(), b.range_m.size());
  EXPECT_EQ(0, std::memcmp(a.range_m.data(), b.range_m.data(), a.range_m.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(a.visual_rgb.data(), b.visual_rgb.data(), a.visual_rgb.size() * sizeof(float)));
}

}  // namespace
}  // namespace littoral::render
