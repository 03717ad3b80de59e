// Error against run time of the clipmap renderer on the demo scene: for each sensor of
// data/demo/lanjaron.toml at 640 x 480, the reference renderer's frame time, then the clipmap's
// for several n and level counts (each covering the whole DTM from the sensor), with its range
// error against the reference (RMS, worst, share of pixels off by more than 1 m, pixels without
// range where the reference has one). Medians of 5 frames after one warm-up frame. CSV on stdout.
// The reference meshes the package's full-resolution grid, so the error is the clipmap's level
// of detail alone. Flights, streaming, the bare-draw floor and the large package are
// `littoral bench clipmap` (src/app/bench_clipmap.cpp). Run through scripts/bench-clipmap.sh.

#include "app/bench_support.hpp"
#include "core/log.hpp"
#include "scene/scene_reader.hpp"
#include "data-prep/prep.hpp"
#include "gl/context.hpp"
#include "gl/gl_info.hpp"
#include "render/clipmap_renderer.hpp"
#include "app/session.hpp"
#include "render/frame_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace littoral {
namespace {

using app::median;

int run(const std::filesystem::path& package_dir) {
  log::set_level("warn");
  if (!std::filesystem::exists(package_dir)) {
    prep::PrepOptions options;
    options.dems = {std::string(LITTORAL_SOURCE_DIR) + "/data/lanjaron/cnig_mdt_lanjaron_25m.tif"};
    options.anchor = {36.958, -3.459, 0.0};
    options.out = package_dir;
    prep::Progress quiet(false);
    prep::run_prep(options, quiet);
  }
  const auto package = package::TerrainPackage::open(package_dir.string());
  Scene scene = read_scene(std::filesystem::path(LITTORAL_SOURCE_DIR) / "data/demo/lanjaron.toml");
  scene.render.terrain = TerrainRenderer::kReference;
  const auto& extent = package.manifest().document.at("grid").at("extent_local_m");
  scene.terrain.window = LocalWindow{extent.at("x_min").get<double>(), extent.at("y_min").get<double>(),
                                     extent.at("x_max").get<double>(), extent.at("y_max").get<double>()};
  scene.terrain.resolution_m = package.manifest().geotransform[1];
  const auto context = gl::create_headless_context();
  app::Session session(scene, app::Session::ContextFactory{}, true);
  const geo::SceneFrame& frame = session.world().frame();
  const gl::GlInfo info = gl::query_gl_info();
  std::printf("# renderer: %s; %s\n", info.renderer.c_str(), info.version.c_str());
  std::printf("sensor,renderer,n,levels,culling,triangles,frame_ms,draw_ms,update_ms,range_rms_m,"
              "range_max_m,over_1m_share,holes\n");
  render::FrameRenderer& reference = session.renderer();
  const std::vector<std::pair<int, int>> configs = {{127, 6}, {255, 5}, {511, 4}, {1023, 3}};
  for (const SensorConfig& sensor : scene.sensors) {
    std::vector<double> times, draws;
    render::SensorFrame truth;
    for (int i = 0; i < 6; ++i) {
      truth = reference.render(sensor);
      if (i == 0) continue;
      times.push_back(truth.timings.total_ms());
      draws.push_back(truth.timings.draw_ms);
    }
    std::printf("%s,reference,,,,%zu,%.2f,%.2f,%.2f,0,0,0,0\n", sensor.name.c_str(),
                session.world().reference_mesh()->triangle_count(), median(times), median(draws),
                0.0);
    const render::SensorView view{geo::intrinsics_of(sensor), truth.pose, sensor.near_m,
                                  sensor.max_range_m};
    for (const auto& [n, levels] : configs) {
      for (const bool culling : {true, false}) {
        render::ClipmapRenderer clipmap(package, frame, n, levels, true);
        clipmap.set_culling(culling);
        std::vector<double> frame_ms, draw_ms, update_ms;
        output::FrameImages images;
        for (int i = 0; i < 6; ++i) {
          images = clipmap.render(view, render::Lighting{});
          if (i == 0) continue;
          frame_ms.push_back(clipmap.last_timings().total_ms());
          draw_ms.push_back(clipmap.last_timings().draw_ms);
          update_ms.push_back(clipmap.last_timings().update_ms);
        }
        const app::RangeError e = app::range_error(truth.images, images);
        std::printf("%s,clipmap,%d,%d,%d,%zu,%.2f,%.2f,%.3f,%.4f,%.3f,%.5f,%zu\n",
                    sensor.name.c_str(), n, levels, culling ? 1 : 0,
                    clipmap.last_timings().triangles, median(frame_ms), median(draw_ms),
                    median(update_ms), e.rms_m, e.max_m, e.over_1m_share, e.holes);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

}  // namespace
}  // namespace littoral

int main(int argc, char** argv) {
  const std::filesystem::path package = argc > 1 ? argv[1] : "out/bench/clipmap-package";
  try {
    return littoral::run(package);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_clipmap: %s\n", e.what());
    return 1;
  }
}
