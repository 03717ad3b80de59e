// Flash-ladar frame rate and error against run time on the demo scene (data/demo/lanjaron.toml,
// its `ladar` sensor over the Lanjaron DTM with CORINE land cover, through the clipmap):
//  1. frames: 128 x 128 and 256 x 256 ladar + visual frames end to end, split into terrain
//     update and draw, read-back, signal model and writing (EXR + PNGs + sidecar), medians of
//     10 frames after a warm-up; CSV block "frames".
//  2. subsamples: n in {1, 2, 4, 8} at 128 x 128 against the mixed-pixel range error at depth
//     edges: for detectors whose footprint (from a 16 x 16-sample G-buffer) spans more than
//     20 m of range, the first return's distance to the nearest surface in the footprint;
//     noise off, threshold just above zero; CSV block "subsamples".
// Run through scripts/bench-ladar.sh.

#include "core/log.hpp"
#include "scene/scene_reader.hpp"
#include "data-prep/prep.hpp"
#include "gl/context.hpp"
#include "gl/gl_info.hpp"
#include "output/atomic_files.hpp"
#include "output/frame_writer.hpp"
#include "app/session.hpp"
#include "render/clipmap_renderer.hpp"
#include "render/frame_renderer.hpp"
#include "world/sidecar.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <vector>

namespace littoral {
namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// A session of `scene` on the current GL context (the benchmark's own).
std::unique_ptr<app::Session> session_of(const Scene& scene) {
  return std::make_unique<app::Session>(scene, app::Session::ContextFactory{}, true);
}

void frames(const Scene& base, const std::filesystem::path& out) {
  std::printf("frames,size_px,subsamples,update_draw_ms,read_back_ms,signal_ms,write_ms,total_ms,"
              "fps,detected_fraction\n");
  for (const int size : {128, 256}) {
    Scene scene = base;
    SensorConfig sensor = scene.sensors.back();
    sensor.width_px = sensor.height_px = size;
    sensor.ladar->subsamples = 1;
    scene.sensors = {sensor};
    const auto session = session_of(scene);
    render::FrameRenderer& renderer = session->renderer();
    std::vector<double> draw, read, signal, write, total;
    double detected = 0.0;
    for (int i = 0; i <= 10; ++i) {
      const auto start = std::chrono::steady_clock::now();
      const render::SensorFrame f = renderer.render(scene.sensors.front(), i);
      const double signal_ms = f.ladar_timings.signal_ms;
      const auto write_start = std::chrono::steady_clock::now();
      output::AtomicFileSet files;
      const nlohmann::json sidecar = world::frame_sidecar(session->world(), renderer.frame_record(f));
      const auto written = output::write_frame(files, out, "ladar", i, f.images, scene.output);
      output::write_sidecar(files, out, "ladar", i, sidecar, written);
      files.commit();
      const double write_ms = ms_since(write_start);
      if (i == 0) continue;
      draw.push_back(f.timings.cpu_ms + f.timings.draw_ms);
      read.push_back(f.timings.read_back_ms);
      signal.push_back(signal_ms);
      write.push_back(write_ms);
      total.push_back(ms_since(start));
      detected = f.ladar->detected_fraction;
    }
    const double t = median(total);
    std::printf("frames,%d,1,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.4f\n", size, median(draw), median(read),
                median(signal), median(write), t, 1000.0 / t, detected);
    std::fflush(stdout);
  }
}

// Per detector of `size` px: the nearest surface over a 16 x 16-sample footprint, and its span.
struct Footprint {
  std::vector<float> nearest, span;
};

Footprint footprints(app::Session& session, const SensorConfig& sensor) {
  constexpr int kFine = 16;
  const geo::SceneFrame& frame = session.world().frame();
  render::ClipmapRenderer clipmap(*session.world().package(), frame, session.plan().levels.n,
                                  session.plan().levels.land_levels.value(), false);
  render::SensorView view{geo::intrinsics_of(sensor), geo::make_sensor_pose(frame, sensor),
                          sensor.near_m, sensor.max_range_m};
  view.intrinsics.width_px *= kFine;
  view.intrinsics.height_px *= kFine;
  const output::FrameImages fine = clipmap.render(view, render::Lighting{});
  Footprint fp;
  const int w = sensor.width_px, h = sensor.height_px;
  fp.nearest.assign(static_cast<std::size_t>(w) * h, std::numeric_limits<float>::quiet_NaN());
  fp.span.assign(fp.nearest.size(), 0.0f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float lo = std::numeric_limits<float>::infinity(), hi = -lo;
      for (int sy = 0; sy < kFine; ++sy) {
        for (int sx = 0; sx < kFine; ++sx) {
          const float r = fine.range_m[static_cast<std::size_t>(y * kFine + sy) * fine.width +
                                       static_cast<std::size_t>(x * kFine + sx)];
          if (std::isnan(r)) continue;
          lo = std::min(lo, r);
          hi = std::max(hi, r);
        }
      }
      if (hi < lo) continue;
      const std::size_t p = static_cast<std::size_t>(y) * w + x;
      fp.nearest[p] = lo;
      fp.span[p] = hi - lo;
    }
  }
  return fp;
}

void subsamples(const Scene& base) {
  std::printf("\nsubsamples,size_px,n,edge_detectors,first_error_mean_m,first_error_median_m,"
              "share_over_5m,frame_ms\n");
  Scene scene = base;
  SensorConfig sensor = scene.sensors.back();
  sensor.width_px = sensor.height_px = 128;
  sensor.ladar->noise_sigma_w_m2 = 0.0;
  sensor.ladar->range_sigma_m = 0.0;
  sensor.ladar->threshold_w_m2 = 1e-30;
  scene.sensors = {sensor};
  const Footprint truth = footprints(*session_of(scene), sensor);
  for (const int n : {1, 2, 4, 8}) {
    sensor.ladar->subsamples = n;
    scene.sensors = {sensor};
    const auto session = session_of(scene);
    render::FrameRenderer& renderer = session->renderer();
    std::vector<double> times;
    render::SensorFrame f;
    for (int i = 0; i <= 5; ++i) {
      const auto start = std::chrono::steady_clock::now();
      f = renderer.render(scene.sensors.front());
      if (i > 0) times.push_back(ms_since(start));
    }
    std::vector<double> errors;
    for (std::size_t p = 0; p < truth.span.size(); ++p) {
      if (!(truth.span[p] > 20.0f)) continue;
      const float first = n > 1 ? f.images.ladar.first_m[p] : f.images.ladar.range_m[p];
      if (std::isnan(first)) continue;
      errors.push_back(std::abs(double{first} - truth.nearest[p]));
    }
    double mean = 0.0;
    std::size_t over = 0;
    for (const double e : errors) {
      mean += e;
      over += e > 5.0;
    }
    mean /= std::max<double>(1.0, static_cast<double>(errors.size()));
    std::printf("subsamples,128,%d,%zu,%.3f,%.3f,%.4f,%.2f\n", n, errors.size(), mean,
                errors.empty() ? 0.0 : median(errors),
                static_cast<double>(over) / std::max<double>(1.0, static_cast<double>(errors.size())),
                median(times));
    std::fflush(stdout);
  }
}

int run(const std::filesystem::path& work) {
  log::set_level("warn");
  const std::string data = std::string(LITTORAL_SOURCE_DIR) + "/data/lanjaron/";
  const std::filesystem::path package_dir = work / "package";
  if (!std::filesystem::exists(package_dir)) {
    prep::PrepOptions options;
    options.dems = {data + "cnig_mdt_lanjaron_25m.tif"};
    options.lcc = data + "clc2018_lanjaron_25m.tif";
    options.legend = "corine";
    options.anchor = {36.958, -3.459, 0.0};
    options.out = package_dir;
    prep::Progress quiet(false);
    prep::run_prep(options, quiet);
  }
  Scene scene = read_scene(std::filesystem::path(LITTORAL_SOURCE_DIR) / "data/demo/lanjaron.toml");
  scene.terrain = TerrainConfig{};
  scene.terrain.package = package_dir.string();
  const auto context = gl::create_headless_context();
  const gl::GlInfo info = gl::query_gl_info();
  std::printf("# renderer: %s; %s\n", info.renderer.c_str(), info.version.c_str());
  const std::filesystem::path out = work / "frames";
  std::filesystem::create_directories(out);
  frames(scene, out);
  subsamples(scene);
  return 0;
}

}  // namespace
}  // namespace littoral

int main(int argc, char** argv) {
  const std::filesystem::path work = argc > 1 ? argv[1] : "out/bench/ladar";
  try {
    return littoral::run(work);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ladar: %s\n", e.what());
    return 1;
  }
}
