#include "app/commands.hpp"
#include "app/gl_platform.hpp"
#include "app/terrain_package.hpp"
#include "core/error.hpp"
#include "core/frame_selection.hpp"
#include "core/log.hpp"
#include "core/scene_reader.hpp"
#include "data-prep/progress.hpp"
#include "geo/trajectory.hpp"
#include "output/atomic_files.hpp"
#include "output/frame_writer.hpp"
#include "output/sidecar.hpp"
#include "render/scene_renderer.hpp"
#include "render/terrain_pass.hpp"

#include <chrono>
#include <fstream>
#include <system_error>

namespace littoral::app {
namespace {

// Per frame and sensor: what the stages cost and what was drawn (not in the sidecars, which
// stay deterministic).
class TimingLog {
 public:
  explicit TimingLog(const std::optional<std::filesystem::path>& path) {
    if (!path) return;
    file_.open(*path);
    if (!file_) throw RuntimeFailure("cannot write " + path->string());
    file_ << "frame,time_s,sensor,update_ms,draw_ms,read_back_ms,ladar_gbuffer_ms,"
             "ladar_signal_ms,write_ms,triangles,water_levels_ms,ocean_ms,ocean_upload_ms,"
             "water_triangles\n";
  }
  void add(int frame, double time_s, const render::SensorFrame& f, double write_ms) {
    if (!file_.is_open()) return;
    file_ << frame << ',' << time_s << ',' << f.sensor->name << ',' << f.timings.cpu_ms << ','
          << f.timings.draw_ms << ',' << f.timings.read_back_ms << ','
          << f.ladar_timings.gbuffer_ms << ',' << f.ladar_timings.signal_ms << ',' << write_ms
          << ',' << f.record.triangles << ',' << f.clipmap.water.levels_ms << ','
          << f.clipmap.water.ocean_ms << ',' << f.clipmap.water.fields_ms << ','
          << f.clipmap.water.draw.triangles << '\n';
    file_.flush();
  }

 private:
  std::ofstream file_;
};

FrameRange frames_to_render(const Scene& scene, const RenderRequest& request) {
  const FrameRange range = request.frames ? parse_frame_range(*request.frames, scene.frames.count)
                                          : FrameRange{0, scene.frames.count};
  const Shard shard = request.shard ? parse_shard(*request.shard) : Shard{};
  return shard_frames(range, shard);
}

void create_output_directory(const std::filesystem::path& out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error || !std::filesystem::is_directory(out_dir)) {
    throw RuntimeFailure("cannot create output directory " + out_dir.string() + ": " +
                         error.message());
  }
}

}  // namespace

// Everything that can fail on bad input (scene, frame selection, DEM, shaders, GL) happens
// before the output directory is touched. Each frame's files (every sensor's) are then written
// together or not at all: a render that fails keeps the frames finished before the failure.
void render_command(const RenderRequest& request, std::ostream& out) {
  Scene scene = read_scene(request.scene_file);
  const FrameRange frames = frames_to_render(scene, request);  // before preparing any terrain
  scene = with_terrain_package(std::move(scene), request.quiet);
  const geo::SceneFrame frame(scene.anchor);
  const render::TerrainScene terrain = render::load_terrain(scene, frame);
  const auto context = make_context(request.platform);
  render::SceneRenderer renderer(scene, frame, terrain);
  create_output_directory(request.out_dir);
  TimingLog timings(request.timings);
  if (frames.size() == 0) log::info("this shard has no frames to render");

  prep::Progress progress(!request.quiet && frames.size() > 1);
  progress.begin("render " + std::to_string(frames.size()) + " frames");
  for (int k = frames.begin; k < frames.end; ++k) {
    const double time_s = scene.frames.time_of(scene.time_s, k);
    output::AtomicFileSet files;
    std::vector<std::filesystem::path> written;
    for (const SensorConfig& sensor : scene.sensors) {
      const SensorConfig posed = geo::sensor_at(frame, sensor, time_s);
      const render::SensorFrame f = renderer.render(posed, k);
      const auto write_start = std::chrono::steady_clock::now();
      nlohmann::json sidecar = output::make_sidecar(scene, posed, k, time_s, frame, f.pose,
                                                    f.record, f.images);
      if (!f.ladar_record.is_null()) sidecar["ladar"] = f.ladar_record;
      const auto paths =
          output::write_frame(files, request.out_dir, sensor.name, k, f.images, scene.output, sidecar);
      written.insert(written.end(), paths.begin(), paths.end());
      timings.add(k, time_s, f, render::milliseconds_since(write_start));
    }
    files.commit();
    for (const auto& path : written) out << path.string() << '\n';
    progress.update(static_cast<double>(k - frames.begin + 1) / frames.size());
  }
  progress.end();
}

}  // namespace littoral::app
