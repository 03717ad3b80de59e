// Scenarios from the command line: a moving ladar over the real Lanjaron DTM rendered whole and
// in three shards gives the same files byte for byte (frames, sidecars, point clouds, noise); --frames picks
// frames; bad selections are refused before anything is written (not even the terrain
// package); --timings writes its CSV; writer threads and the EXR compression change no value.

#include "app/cli_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <fstream>
#include <set>

namespace littoral::app {
namespace {

using ::testing::HasSubstr;

// Six frames at 2 Hz of a ladar flying north-east over the anchor, with noise and subsamples,
// writing point clouds.
std::filesystem::path scenario(const std::string& directory) {
  return small_scene(directory,
                     "position = { lat_deg = 36.958, lon_deg = -3.459, height_m = 4500.0 }\n"
                     "orientation = { pitch_deg = -90.0 }\n",
                     "[[sensor.keyframe]]\ntime_s = 0.0\n"
                     "position = { lat_deg = 36.950, lon_deg = -3.465, height_m = 3000.0 }\n"
                     "orientation = { heading_deg = 30.0, pitch_deg = -60.0 }\n"
                     "[[sensor.keyframe]]\ntime_s = 3.0\n"
                     "position = { lat_deg = 36.960, lon_deg = -3.455, height_m = 3200.0 }\n"
                     "orientation = { heading_deg = 40.0, pitch_deg = -55.0 }\n"
                     "[sensor.ladar]\nsubsamples = 2\nnoise_sigma_w_m2 = 1e-8\n"
                     "[frames]\nrate_hz = 2.0\nduration_s = 3.0\n"
                     "[output]\npoints = [\"las\", \"ply\"]\n");
}

std::set<std::string> names_in(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

std::string bytes_of(const std::filesystem::path& path) {
  std::string bytes(std::filesystem::file_size(path), '\0');
  std::ifstream file(path, std::ios::binary);
  file.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

TEST(ScenarioTest, ShardsTogetherAreByteIdenticalToOneRun) {
  use_fresh_cache("scenario_cache");
  const auto scene = scenario("scenario");
  const auto whole = test::fresh_output_dir("scenario_whole");
  const auto sharded = test::fresh_output_dir("scenario_sharded");
  ASSERT_EQ(run_cli({"-q", "render", scene.string(), "--out", whole.string()}).code, kExitSuccess);
  for (const char* shard : {"2/3", "0/3", "1/3"}) {  // any order: no shard depends on another
    const Result r = run_cli({"-q", "render", scene.string(), "--out", sharded.string(), "--shard", shard});
    ASSERT_EQ(r.code, kExitSuccess) << shard << ": " << r.err;
  }
  const std::set<std::string> names = names_in(whole);
  EXPECT_EQ(names.size(), 6u * 8u);  // exr, range, visual and two ladar PNGs, sidecar, LAS, PLY
  EXPECT_EQ(names_in(sharded), names);
  for (const std::string& name : names) {
    EXPECT_TRUE(bytes_of(whole / name) == bytes_of(sharded / name)) << name << " differs";
  }
  // Every frame complete as the plan expects it (point clouds included): --resume renders none.
  const Result resumed = run_cli({"-q", "render", scene.string(), "--out", whole.string(), "--resume"});
  ASSERT_EQ(resumed.code, kExitSuccess) << resumed.err;
  EXPECT_EQ(resumed.out, "") << "a complete set renders nothing again";
  // The point clouds again from the frames' EXRs and sidecars: the same bytes.
  const auto again = test::fresh_output_dir("scenario_points_again");
  std::vector<std::string> args{"-q", "points", "--out", again.string(), "--format", "las,ply"};
  for (int k = 0; k < 6; ++k) args.push_back((whole / ("nadir_00000" + std::to_string(k) + ".exr")).string());
  const Result points = run_cli(args);
  ASSERT_EQ(points.code, kExitSuccess) << points.err;
  EXPECT_EQ(names_in(again).size(), 12u);
  for (const std::string& name : names_in(again)) {
    EXPECT_TRUE(bytes_of(again / name) == bytes_of(whole / name)) << name << " differs from the render's";
  }
  // The sensor moved: first and last sidecars have different poses and times.
  const nlohmann::json first = read_json(whole / "nadir_000000.json");
  const nlohmann::json last = read_json(whole / "nadir_000005.json");
  EXPECT_DOUBLE_EQ(last["time_s"].get<double>(), 2.5);
  EXPECT_NE(first["sensor"]["pose"]["geodetic"], last["sensor"]["pose"]["geodetic"]);
  EXPECT_EQ(first["scenario"]["frame_count"], 6);
}

// Writer threads and the queue change when files are written, never what: frames written on
// the render thread and by three writers are the same bytes, printed in frame order. A lossless
// EXR compression other than zip keeps every channel's values.
TEST(ScenarioTest, WriterThreadsAndCompressionChangeNoValue) {
  use_fresh_cache("scenario_writers_cache");
  const auto render = [](const std::string& output_keys, const std::string& out_name) {
    const auto scene = scenario("scenario_writers");
    std::ofstream(scene, std::ios::app) << output_keys;
    const auto out = test::fresh_output_dir(out_name);
    const Result r = run_cli({"-q", "render", scene.string(), "--out", out.string()});
    EXPECT_EQ(r.code, kExitSuccess) << r.err;
    return std::make_pair(out, r.out);
  };
  const auto [inline_dir, inline_printed] = render("writer_threads = 0\n", "scenario_writers_inline");
  const auto [queued_dir, queued_printed] = render("writer_threads = 3\nqueue_frames = 5\n", "scenario_writers_three");
  const std::set<std::string> names = names_in(inline_dir);
  EXPECT_EQ(names.size(), 6u * 8u);
  EXPECT_EQ(names_in(queued_dir), names);
  for (const std::string& name : names) {
    EXPECT_TRUE(bytes_of(inline_dir / name) == bytes_of(queued_dir / name)) << name << " differs";
  }
  std::string expected_order = inline_printed;
  for (std::size_t at = 0; (at = expected_order.find(inline_dir.string(), at)) != std::string::npos;) {
    expected_order.replace(at, inline_dir.string().size(), queued_dir.string());
  }
  EXPECT_EQ(queued_printed, expected_order) << "files printed in the same (frame) order";
  const auto [piz_dir, piz_printed] = render("exr_compression = \"piz\"\n", "scenario_writers_piz");
  for (const char* channel : {"range", "ladar.range", "ladar.intensity", "ladar.last.material"}) {
    int width = 0;
    const auto zip = exr_channel(inline_dir / "nadir_000003.exr", channel, width);
    const auto piz = exr_channel(piz_dir / "nadir_000003.exr", channel, width);
    ASSERT_EQ(zip.size(), piz.size());
    EXPECT_TRUE(std::equal(zip.begin(), zip.end(), piz.begin(), [](float a, float b) {
      return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
    })) << channel;
  }
  EXPECT_FALSE(bytes_of(inline_dir / "nadir_000003.exr") == bytes_of(piz_dir / "nadir_000003.exr"));
}

TEST(ScenarioTest, FramesOptionPicksFramesAndTimingsAreWritten) {
  use_fresh_cache("scenario_frames_cache");
  const auto scene = scenario("scenario_frames");
  const auto out = test::fresh_output_dir("scenario_frames_out");
  const auto timings = out.parent_path() / "scenario_timings.csv";
  const Result r = run_cli({"-q", "render", scene.string(), "--out", out.string(), "--frames", "2:4",
                            "--timings", timings.string()});
  ASSERT_EQ(r.code, kExitSuccess) << r.err;
  const std::set<std::string> names = names_in(out);
  EXPECT_TRUE(names.count("nadir_000002.exr") && names.count("nadir_000003.json"));
  EXPECT_FALSE(names.count("nadir_000001.exr") || names.count("nadir_000004.exr"));
  std::ifstream csv(timings);
  std::string header, line;
  std::getline(csv, header);
  EXPECT_THAT(header, HasSubstr("frame,time_s,sensor,update_ms,draw_ms"));
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 2);
}

TEST(ScenarioTest, BadSelectionsAreRefusedBeforeAnythingIsWritten) {
  const auto cache = use_fresh_cache("scenario_bad_cache");
  const auto scene = scenario("scenario_bad");
  const auto out = test::fresh_output_dir("scenario_bad_out") / "never";
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--frames", "4:9"}, {"--shard", "3/3"}, {"--frames", "x"}}) {
    std::vector<std::string> args{"render", scene.string(), "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = run_cli(args);
    EXPECT_EQ(r.code, kExitBadInput) << extra[1];
    EXPECT_THAT(r.err, HasSubstr(extra[0] + " " + extra[1]));
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_FALSE(std::filesystem::exists(cache / "packages"));  // no terrain prepared either
  }
}

}  // namespace
}  // namespace littoral::app
