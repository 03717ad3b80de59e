// Asynchronous level streaming from the real Lanjarón package: the wrapped textures the
// streamer's uploads build equal direct reads at every current level after any walk (jumps and
// negative coordinates included); slow I/O lowers the detail, never leaves a level without data;
// the byte budget holds per update; counters add up; a package server that goes away lowers the
// detail, never stops the flight, and the levels come back when it returns.

#include "clipmap/streamer.hpp"
#include "data-prep/prep_fixtures.hpp"
#include "support/nginx.hpp"

#include <cpl_conv.h>
#include <gdal.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <thread>

namespace littoral::clipmap {
namespace {

using namespace std::chrono_literals;

// The HTTP test wants a package larger than GDAL's caches, so that a flight keeps reading from
// the server: the /vsicurl/ region cache is sized when GDAL's file system starts (before any
// test runs), hence an environment variable set before main.
const bool kSmallCurlCache = setenv("CPL_VSIL_CURL_CACHE_SIZE", "32768", 0) == 0;

class StreamerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto options = prep::test::options_for("clipmap_streamer", {prep::test::lanjaron_dem()},
                                           prep::test::lanjaron_anchor());
    options.lcc = prep::test::lanjaron_clc();
    options.legend = "corine";
    prep::test::run_quietly(options);
    package_dir_ = new std::filesystem::path(options.out);
    package_ = new package::TerrainPackage(package::TerrainPackage::open(options.out.string()));
  }
  static void TearDownTestSuite() {
    delete package_;
    delete package_dir_;
  }

  // The renderer's textures, kept on the CPU: every upload applied.
  struct Mirror {
    Mirror(int n, int levels)
        : texels(static_cast<std::size_t>(levels), ToroidalBuffer<Texel>(n)),
          classes(static_cast<std::size_t>(levels), ToroidalBuffer<std::uint8_t>(n)),
          normals(static_cast<std::size_t>(levels), ToroidalBuffer<NormalQuad>(n)) {}
    void apply(const StreamUpdate& update) {
      for (const TexelUpload& upload : update.uploads) {
        const auto level = static_cast<std::size_t>(upload.level);
        ASSERT_EQ(upload.classes.size(), upload.texels.size());
        ASSERT_EQ(upload.normals.size(), upload.texels.size());
        for (int j = 0; j < upload.rect.height; ++j) {
          for (int i = 0; i < upload.rect.width; ++i) {
            const auto k = static_cast<std::size_t>(j) * upload.rect.width + i;
            texels[level].at(upload.rect.sample_x + i, upload.rect.sample_y + j) = upload.texels[k];
            classes[level].at(upload.rect.sample_x + i, upload.rect.sample_y + j) = upload.classes[k];
            normals[level].at(upload.rect.sample_x + i, upload.rect.sample_y + j) = upload.normals[k];
          }
        }
      }
    }
    std::vector<ToroidalBuffer<Texel>> texels;
    std::vector<ToroidalBuffer<std::uint8_t>> classes;
    std::vector<ToroidalBuffer<NormalQuad>> normals;
  };

  // Every level from `first` on holds, over its whole window at the viewer, what a direct read
  // gives (sampled: 40 random vertices a level, and the four corners).
  void expect_current(const ClipmapLayout& layout, LevelStore& direct, const Mirror& mirror,
                      double x, double y, int first, const std::string& where) {
    const std::vector<Int2> origins =
        layout.origins_around(direct.viewer_cells(x), direct.viewer_cells(y));
    std::uniform_int_distribution<int> pick(0, layout.n() - 1);
    for (int level = first; level < layout.level_count(); ++level) {
      const Int2 o = origins[static_cast<std::size_t>(level)];
      std::vector<std::pair<int, int>> at = {{0, 0}, {layout.n() - 1, 0}, {0, layout.n() - 1},
                                             {layout.n() - 1, layout.n() - 1}};
      for (int k = 0; k < 40; ++k) at.emplace_back(pick(random_), pick(random_));
      for (const auto& [i, j] : at) {
        const Texel expected = direct.texel_at(level, o.x + i, o.y + j);
        const Texel got = mirror.texels[static_cast<std::size_t>(level)].at(o.x + i, o.y + j);
        for (std::size_t c = 0; c < 4; ++c) {
          ASSERT_TRUE(got[c] == expected[c] || (std::isnan(got[c]) && std::isnan(expected[c])))
              << where << " level " << level << " vertex " << o.x + i << "," << o.y + j;
        }
        ASSERT_EQ(mirror.classes[static_cast<std::size_t>(level)].at(o.x + i, o.y + j),
                  direct.class_at(level, o.x + i, o.y + j));
        ASSERT_EQ(mirror.normals[static_cast<std::size_t>(level)].at(o.x + i, o.y + j),
                  direct.normals_at(level, o.x + i, o.y + j));
      }
    }
  }

  static package::TerrainPackage* package_;
  static std::filesystem::path* package_dir_;
  const geo::SceneFrame frame_{prep::test::lanjaron_anchor()};
  std::mt19937 random_{11};
};
package::TerrainPackage* StreamerTest::package_ = nullptr;
std::filesystem::path* StreamerTest::package_dir_ = nullptr;

TEST_F(StreamerTest, CurrentLevelsEqualDirectReadsAfterAnyWalk) {
  const ClipmapLayout layout(63, 4);
  LevelStore render_store(*package_, frame_, layout), direct(*package_, frame_, layout);
  LevelStreamer streamer(*package_, frame_, layout, render_store, StreamOptions{});
  Mirror mirror(63, 4);
  std::uniform_real_distribution<double> step(-120.0, 120.0);
  double x = -2000.0, y = -5000.0;  // south-west of the anchor: negative lattice coordinates
  for (int frame = 0; frame < 60; ++frame) {
    if (frame == 20) x += 9000.0;   // a teleport across the package, beyond every level
    if (frame == 40) y += 1000.0;   // a jump past the finer levels' caches, not the coarsest's
    x += step(random_);
    y += step(random_);
    const StreamUpdate update = streamer.update(x, y, 0);
    mirror.apply(update);
    ASSERT_LT(update.first_current, layout.level_count()) << "frame " << frame;
    expect_current(layout, direct, mirror, x, y, update.first_current, "frame " + std::to_string(frame));
    ASSERT_TRUE(streamer.wait_idle(30s));
    // With the caches filled and room in the budget, one more update makes every level current.
    const StreamUpdate settled = streamer.update(x, y, 0);
    mirror.apply(settled);
    ASSERT_EQ(settled.first_current, 0) << "frame " << frame;
    expect_current(layout, direct, mirror, x, y, 0, "settled frame " + std::to_string(frame));
  }
  const StreamCounters c = streamer.counters();
  EXPECT_EQ(c.strips_requested, c.strips_served);
  EXPECT_GT(c.bytes_read, 0u);
  EXPECT_EQ(c.blocking_fills, 2u);   // the first frame and the teleport: the coarsest level only
}

// With I/O slower than the flight, the render thread never waits: updates report coarser first
// levels, the coarsest level always has data, and what is reported current is right.
TEST_F(StreamerTest, SlowReadsLowerDetailWithoutHoles) {
  const ClipmapLayout layout(63, 4);
  LevelStore render_store(*package_, frame_, layout), direct(*package_, frame_, layout);
  StreamOptions options;
  options.io_threads = 1;
  options.read_delay_ms = 40.0;
  LevelStreamer streamer(*package_, frame_, layout, render_store, options);
  Mirror mirror(63, 4);
  double y = 0.0;
  int lowered = 0;
  for (int frame = 0; frame < 40; ++frame) {
    y += 200.0;   // 8 finest cells a frame: level 0's guard lasts a frame or two
    const StreamUpdate update = streamer.update(0.0, y, 0);
    mirror.apply(update);
    ASSERT_LE(update.first_current, layout.level_count() - 1);
    lowered += update.first_current > 0;
    expect_current(layout, direct, mirror, 0.0, y, update.first_current, "frame " + std::to_string(frame));
  }
  EXPECT_GE(lowered, 1);   // at least the first frame: only the coarsest level is there
  const StreamCounters c = streamer.counters();
  EXPECT_GE(c.blocking_fills, 1u);
  EXPECT_GT(c.levels_waiting, 0u);
  ASSERT_TRUE(streamer.wait_idle(60s));
  EXPECT_GT(streamer.counters().latency_count, 0u);
  EXPECT_GE(streamer.counters().latency_ms_max, 40.0);
  const StreamUpdate settled = streamer.update(0.0, y, 0);
  mirror.apply(settled);
  EXPECT_EQ(settled.first_current, 0);
  expect_current(layout, direct, mirror, 0.0, y, 0, "settled");
}

TEST_F(StreamerTest, EachUpdateKeepsToTheByteBudget) {
  const int n = 63, levels = 4;
  const ClipmapLayout layout(n, levels);
  LevelStore render_store(*package_, frame_, layout), direct(*package_, frame_, layout);
  StreamOptions options;
  const std::size_t level_bytes = std::size_t{n} * n * (sizeof(Texel) + kNormalQuadBytes + 1);
  options.budget_bytes = level_bytes + level_bytes / 2;   // one whole level an update
  LevelStreamer streamer(*package_, frame_, layout, render_store, options);
  Mirror mirror(n, levels);
  const StreamUpdate start = streamer.update(0.0, 0.0, 0);   // the coarsest, a blocking fill
  mirror.apply(start);
  EXPECT_EQ(start.first_current, levels - 1);
  EXPECT_EQ(start.bytes, level_bytes);
  // Level 2's cache may already hold its target during that first update (the I/O threads
  // started with it): it is then put off by the budget, a deferral not counted below.
  const std::uint64_t deferred_at_start = streamer.counters().levels_deferred;
  ASSERT_TRUE(streamer.wait_idle(30s));
  std::vector<int> firsts;
  std::uint64_t total = 0;
  for (int k = 0; k < levels; ++k) {
    const StreamUpdate update = streamer.update(0.0, 0.0, 0);
    mirror.apply(update);
    EXPECT_LE(update.bytes, options.budget_bytes);
    total += update.bytes;
    firsts.push_back(update.first_current);
  }
  // The three finer levels arrive one an update, coarse to fine; then nothing is left to do.
  EXPECT_EQ(firsts, (std::vector<int>{2, 1, 0, 0}));
  expect_current(layout, direct, mirror, 0.0, 0.0, 0, "filled");
  const StreamCounters c = streamer.counters();
  EXPECT_EQ(c.levels_deferred - deferred_at_start, 2u);
  EXPECT_EQ(c.bytes_uploaded, total + level_bytes);   // the blocking fill of the coarsest
  EXPECT_EQ(c.texels_uploaded, std::uint64_t{levels} * n * n);
  EXPECT_EQ(streamer.cache_bytes_per_level(),
            std::size_t{n + 32} * (n + 32) * (sizeof(Texel) + kNormalQuadBytes + 1));
}

// One streamer for a level set's land and water layers (level_set.hpp): one pool of I/O threads
// and one byte budget for both. The first update fills each layer's coarsest level in place;
// then no update moves more bytes than the budget for the two together, the layers' levels
// arrive coarse to fine (the water's finer-than-land level last), and both end current, equal
// to direct reads of each layer.
TEST_F(StreamerTest, OneStreamerOneBudgetForLandAndWater) {
  const int n = 63;
  const ClipmapLayout land_layout(n, 3), water_layout(n, 5, 1);
  LevelStore land(*package_, frame_, land_layout), land_direct(*package_, frame_, land_layout);
  LevelStore water(*package_, frame_, water_layout, StoreLayer::kWater, -1);
  LevelStore water_direct(*package_, frame_, water_layout, StoreLayer::kWater, -1);
  for (LevelStore* store : {&water, &water_direct}) store->set_sea_beyond_data(true);
  StreamOptions options;
  const std::size_t land_bytes = std::size_t{n} * n * (sizeof(Texel) + kNormalQuadBytes + 1);
  options.budget_bytes = land_bytes + land_bytes / 2;
  LevelStreamer streamer(*package_, frame_, {{&land, land_layout, 1}, {&water, water_layout, 0}}, options);
  Mirror land_mirror(n, 3);
  std::vector<ToroidalBuffer<Texel>> water_mirror(5, ToroidalBuffer<Texel>(n));
  const auto apply = [&](const std::vector<StreamUpdate>& updates) {
    land_mirror.apply(updates[0]);
    for (const TexelUpload& upload : updates[1].uploads) {
      for (int j = 0; j < upload.rect.height; ++j) {
        for (int i = 0; i < upload.rect.width; ++i) {
          water_mirror[static_cast<std::size_t>(upload.level)].at(upload.rect.sample_x + i, upload.rect.sample_y + j) =
              upload.texels[static_cast<std::size_t>(j) * upload.rect.width + i];
        }
      }
    }
  };
  const double x = 1500.0, y = -800.0;
  const std::vector<StreamUpdate> start = streamer.update(x, y, {0, 0});
  apply(start);
  EXPECT_EQ(start[0].first_current, 2);  // each layer's coarsest, in place
  EXPECT_EQ(start[1].first_current, 4);
  // One blocking fill a layer at most: while the land's coarsest level is read on this thread, an
  // I/O thread may have brought the water's in already.
  EXPECT_GE(streamer.counters().blocking_fills, 1u);
  EXPECT_LE(streamer.counters().blocking_fills, 2u);
  std::vector<std::pair<int, int>> firsts;
  for (int k = 0; k < 12; ++k) {
    ASSERT_TRUE(streamer.wait_idle(30s));
    const std::vector<StreamUpdate> update = streamer.update(x, y, {0, 0});
    apply(update);
    EXPECT_LE(update[0].bytes + update[1].bytes, options.budget_bytes) << "update " << k;
    firsts.emplace_back(update[0].first_current, update[1].first_current);
  }
  EXPECT_EQ(firsts.back(), std::make_pair(0, 0));
  for (std::size_t k = 1; k < firsts.size(); ++k) {  // detail only ever arrives
    EXPECT_LE(firsts[k].first, firsts[k - 1].first);
    EXPECT_LE(firsts[k].second, firsts[k - 1].second);
  }
  EXPECT_GT(streamer.counters().levels_deferred, 0u);  // the budget bound across the layers
  expect_current(land_layout, land_direct, land_mirror, x, y, 0, "land");
  const std::vector<Int2> origins =
      water_layout.origins_around(water_direct.viewer_cells(x), water_direct.viewer_cells(y));
  for (int level = 0; level < 5; ++level) {
    const Int2 o = origins[static_cast<std::size_t>(level)];
    for (const auto& [i, j] : {std::pair{0, 0}, {n - 1, 0}, {0, n - 1}, {n - 1, n - 1}, {31, 17}}) {
      const Texel expected = water_direct.texel_at(level, o.x + i, o.y + j);
      const Texel got = water_mirror[static_cast<std::size_t>(level)].at(o.x + i, o.y + j);
      for (std::size_t c = 0; c < 4; ++c) {
        ASSERT_TRUE(got[c] == expected[c] || (std::isnan(got[c]) && std::isnan(expected[c])))
            << "water level " << level << " vertex " << o.x + i << "," << o.y + j;
      }
    }
  }
  EXPECT_EQ(streamer.cache_bytes(),
            std::size_t{n + 32} * (n + 32) * ((sizeof(Texel) + kNormalQuadBytes + 1) * 3 + sizeof(Texel) * 5));
}

// The package over HTTP; the server stopped mid-flight and started again: no update throws,
// what is reported current is right throughout, the finer levels wait while the server is away
// (one outage, failed reads counted) and are all current again soon after it returns.
TEST_F(StreamerTest, AServerThatGoesAwayLowersDetailAndRecovers) {
  setenv("no_proxy", "127.0.0.1", 1);
  CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", "EMPTY_DIR");
  ASSERT_TRUE(kSmallCurlCache);
  GDALSetCacheMax64(std::int64_t{300} << 10);   // about one decoded 256 x 256 tile
  test::Nginx server(package_dir_->parent_path());
  const auto remote = package::TerrainPackage::open(server.url() + "/" + package_dir_->filename().string());
  const ClipmapLayout layout(63, 4);
  LevelStore render_store(remote, frame_, layout), direct(*package_, frame_, layout);
  LevelStreamer streamer(remote, frame_, layout, render_store, StreamOptions{});
  Mirror mirror(63, 4);
  double y = -8000.0;   // from the package's south edge northwards
  // 8 finest cells a frame: level 0's cache needs new strips every frame or two; 12 frames stay
  // within the coarsest level's cache (16 of its 200 m cells), which thus never needs the server.
  auto fly = [&](int frames, const std::string& phase) {
    int lowered = 0;
    for (int frame = 0; frame < frames; ++frame) {
      y += 200.0;
      StreamUpdate update;
      EXPECT_NO_THROW(update = streamer.update(0.0, y, 0)) << phase << " frame " << frame;
      mirror.apply(update);
      lowered += update.first_current > 0;
      expect_current(layout, direct, mirror, 0.0, y, update.first_current, phase + " frame " + std::to_string(frame));
      std::this_thread::sleep_for(20ms);
    }
    return lowered;
  };
  fly(5, "served");
  ASSERT_TRUE(streamer.wait_idle(30s));
  EXPECT_EQ(streamer.counters().read_failures, 0u);

  server.stop();
  EXPECT_GE(fly(12, "server away"), 6);
  StreamCounters c = streamer.counters();
  EXPECT_GT(c.read_failures, 0u);
  EXPECT_EQ(c.outages, 1u);
  EXPECT_THAT(c.last_error, ::testing::HasSubstr("/vsicurl/" + server.url()));

  server.start();
  int first = layout.level_count();
  for (int k = 0; k < 100 && first > 0; ++k) {   // retries come at most 4 s apart
    std::this_thread::sleep_for(100ms);
    const StreamUpdate update = streamer.update(0.0, y, 0);
    mirror.apply(update);
    first = update.first_current;
  }
  EXPECT_EQ(first, 0);
  expect_current(layout, direct, mirror, 0.0, y, 0, "recovered");
  EXPECT_EQ(streamer.counters().outages, 1u);
  CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", nullptr);
}

}  // namespace
}  // namespace littoral::clipmap
