// Frame time of the reference renderer on the demo scene: the baseline the clipmap renderer
// must beat. Each repetition renders one frame of the demo's oblique sensor (640 x 480 by
// default) and reports its parts as counters. Run through scripts/bench-reference.sh, which
// writes CSV and records the machine and renderer.

#include "core/log.hpp"
#include "scene/scene_reader.hpp"
#include "gl/context.hpp"
#include "gl/gl_info.hpp"
#include "app/session.hpp"
#include "render/frame_renderer.hpp"

#include <benchmark/benchmark.h>

#include <memory>

namespace littoral {
namespace {

struct Fixture {
  std::unique_ptr<gl::Context> context;
  std::unique_ptr<app::Session> session;

  static Fixture& get() {
    static Fixture fixture = [] {
      Fixture f;
      Scene scene = read_scene(std::filesystem::path(LITTORAL_SOURCE_DIR) / "data/demo/lanjaron.toml");
      scene.render.terrain = TerrainRenderer::kReference;
      f.context = gl::create_headless_context();
      f.session = std::make_unique<app::Session>(std::move(scene), app::Session::ContextFactory{}, true);
      const gl::GlInfo info = gl::query_gl_info();
      benchmark::AddCustomContext("gl_renderer", info.renderer);
      benchmark::AddCustomContext("gl_version", info.version);
      benchmark::AddCustomContext("gl_platform", f.context->platform_description());
      return f;
    }();
    return fixture;
  }
};

void reference_frame(benchmark::State& state) {
  Fixture& fixture = Fixture::get();
  const SensorConfig& sensor = fixture.session->scene().sensors.at(static_cast<std::size_t>(state.range(0)));
  render::FrameTimings timings;
  for (auto _ : state) {
    const render::SensorFrame frame = fixture.session->renderer().render(sensor);
    timings = frame.timings;
    state.SetIterationTime(timings.total_ms() / 1000.0);
  }
  state.counters["triangles"] = static_cast<double>(fixture.session->world().reference_mesh()->triangle_count());
  state.counters["cpu_ms"] = timings.cpu_ms;
  state.counters["draw_ms"] = timings.draw_ms;
  state.counters["read_back_ms"] = timings.read_back_ms;
  state.counters["pixels"] = sensor.width_px * sensor.height_px;
  state.SetLabel(sensor.name);
}

// 20 repetitions of one frame each: the median is over 20 frames.
BENCHMARK(reference_frame)->Arg(0)->Arg(1)->Iterations(1)->Repetitions(20)->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace littoral

int main(int argc, char** argv) {
  littoral::log::set_level("warn");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
