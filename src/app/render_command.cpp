#include "app/commands.hpp"
#include "app/gl_platform.hpp"
#include "app/session.hpp"
#include "core/error.hpp"
#include "core/frame_selection.hpp"
#include "core/log.hpp"
#include "scene/scene_reader.hpp"
#include "data-prep/progress.hpp"
#include "output/atomic_files.hpp"
#include "output/file_names.hpp"
#include "output/frame_queue.hpp"
#include "points/frame_points.hpp"
#include "points/height_raster.hpp"
#include "render/frame_renderer.hpp"
#include "world/sidecar.hpp"

#include <chrono>
#include <fstream>
#include <memory>
#include <sstream>
#include <set>
#include <system_error>

namespace littoral::app {
namespace {

// Per frame and sensor: what the stages cost and what was drawn (not in the sidecars, which
// stay deterministic). A row is made on the render thread, its writing time added when the
// frame is committed.
class TimingLog {
 public:
  struct Row {
    std::string before_write, after_write;
  };
  explicit TimingLog(const std::optional<std::filesystem::path>& path) {
    if (!path) return;
    file_.open(*path);
    if (!file_) throw RuntimeFailure("cannot write " + path->string());
    file_ << "frame,time_s,sensor,update_ms,draw_ms,read_back_ms,ladar_gbuffer_ms,"
             "ladar_signal_ms,write_ms,triangles,water_levels_ms,ocean_ms,ocean_upload_ms,"
             "water_triangles,fleet_ms,regions_drawn,regions_culled,index_bytes\n";
  }
  Row row(int frame, double time_s, const render::SensorFrame& f, const render::FrameRenderer& renderer) const {
    if (!file_.is_open()) return {};
    std::ostringstream before, after;
    before << frame << ',' << time_s << ',' << f.sensor->name << ',' << f.timings.cpu_ms << ','
           << f.timings.draw_ms << ',' << f.timings.read_back_ms << ',' << f.ladar_timings.gbuffer_ms << ','
           << f.ladar_timings.signal_ms << ',';
    after << ',' << f.triangles << ',' << f.clipmap.water.levels_ms << ',' << f.ocean_ms << ','
          << f.clipmap.water.fields_ms << ',' << f.clipmap.water.draw.triangles << ',' << f.fleet_ms << ','
          << f.clipmap.regions_drawn + f.clipmap.water.draw.regions_drawn << ','
          << f.clipmap.regions_culled + f.clipmap.water.draw.regions_culled << ',' << renderer.index_bytes() << '\n';
    return {before.str(), after.str()};
  }
  void add(const Row& row, double write_ms) {
    if (!file_.is_open()) return;
    file_ << row.before_write << write_ms << row.after_write;
    file_.flush();
  }

 private:
  std::ofstream file_;
};

// What one sensor's frame writes, made on the render thread: the images, the sidecar, the
// point clouds' inputs and the timing row; the milliseconds its files took, once written.
struct SensorOutput {
  render::SensorFrame frame;
  nlohmann::json sidecar;
  double time_s = 0.0;
  TimingLog::Row timing;
  double write_ms = 0.0;
};

FrameRange frames_to_render(const Scene& scene, const RenderRequest& request) {
  const FrameRange range = request.frames ? parse_frame_range(*request.frames, scene.frames.count)
                                          : FrameRange{0, scene.frames.count};
  const Shard shard = request.shard ? parse_shard(*request.shard) : Shard{};
  return shard_frames(range, shard);
}

// Says once per sensor when its view is too oblique for a good height raster.
void warn_if_oblique(const geo::SceneFrame& frame, const render::SensorFrame& f, std::set<std::string>& warned) {
  constexpr double kNearNadirDeg = 30.0;
  const double off_nadir = points::off_nadir_deg(frame, f.pose);
  if (off_nadir > kNearNadirDeg && warned.insert(f.sensor->name).second) {
    log::warn(f.sensor->name + " looks " + std::to_string(static_cast<int>(off_nadir)) +
              " deg off nadir: its height rasters have holes behind relief and coarser cells far away");
  }
}

// Stages the frame's range as a height raster.
std::filesystem::path write_height(output::AtomicFileSet& files, const std::filesystem::path& out_dir,
                                   const geo::SceneFrame& frame, const render::SensorFrame& f, int k) {
  const auto path = out_dir / output::frame_file_name(f.sensor->name, k, output::kHeightTiffSuffix);
  const points::HeightRaster raster = points::height_raster(f.images.range_m, geo::intrinsics_of(f.posed), f.pose, frame);
  points::write_height_geotiff(files.stage(path), raster,
                               "littoral " + f.sensor->name + " frame " + std::to_string(k) + ": mean height and range per cell");
  return path;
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
// together or not at all, in frame order, by the scene's writer threads while the next frames
// render (output/frame_queue.hpp): a render that fails keeps the frames finished before the
// failure.
void render_command(const RenderRequest& request, std::ostream& out) {
  if (request.write && request.out_dir.empty()) throw InputError("littoral render: --out DIR is required (or --no-write)");
  Scene scene = read_scene(request.scene_file);
  const FrameRange frames = frames_to_render(scene, request);  // before preparing any terrain
  Session session(std::move(scene), [&] { return make_context(request.platform); }, request.quiet);
  const Scene& scene_read = session.scene();
  const geo::SceneFrame& scene_frame = session.world().frame();
  render::FrameRenderer& renderer = session.renderer();
  if (request.write) create_output_directory(request.out_dir);
  TimingLog timings(request.timings);
  std::set<std::string> warned_oblique;  // sensors told once that their view is far from nadir
  std::optional<points::FramePointWriter> point_writer;
  if (session.plan().points.in) {
    point_writer.emplace(scene_read.points, scene_frame, session.world().boat_of_material());
  }
  const bool geotiff = session.plan().geotiff.in;
  if (frames.size() == 0) log::info("this shard has no frames to render");

  prep::Progress progress(!request.quiet && frames.size() > 1);
  progress.begin("render " + std::to_string(frames.size()) + " frames");
  output::FrameQueue queue(scene_read.output.writer_threads, scene_read.output.queue_frames);
  const auto run_start = std::chrono::steady_clock::now();
  for (int k = frames.begin; k < frames.end; ++k) {
    auto outputs = std::make_shared<std::vector<SensorOutput>>();
    for (const SensorConfig& sensor : scene_read.sensors) {
      SensorOutput& o = outputs->emplace_back();
      o.frame = renderer.render(sensor, k);
      o.sidecar = world::frame_sidecar(session.world(), renderer.frame_record(o.frame));
      o.time_s = session.world().time_s();
      o.timing = timings.row(k, o.time_s, o.frame, renderer);
      if (geotiff && o.frame.images.has_range()) warn_if_oblique(scene_frame, o.frame, warned_oblique);
    }
    auto written = std::make_shared<std::vector<std::filesystem::path>>();
    output::FrameJob job;
    job.stage = [&, k, outputs, written](output::AtomicFileSet& files) {
      if (!request.write) return;
      for (SensorOutput& o : *outputs) {
        const auto start = std::chrono::steady_clock::now();
        const render::SensorFrame& f = o.frame;
        const auto paths = points::write_sensor_frame(
            files, request.out_dir, f.sensor->name, k, {f.images, o.sidecar, geo::intrinsics_of(f.posed), f.pose, o.time_s},
            scene_read.output, point_writer ? &*point_writer : nullptr);
        written->insert(written->end(), paths.begin(), paths.end());
        if (geotiff && f.images.has_range()) written->push_back(write_height(files, request.out_dir, scene_frame, f, k));
        o.write_ms = render::milliseconds_since(start);
      }
    };
    job.committed = [&, k, outputs, written] {
      for (const SensorOutput& o : *outputs) timings.add(o.timing, o.write_ms);
      for (const auto& path : *written) out << path.string() << '\n';
      progress.update(static_cast<double>(k - frames.begin + 1) / frames.size());
    };
    queue.submit(std::move(job));
  }
  queue.finish();
  progress.end();
  if (frames.size() > 0) {
    const double seconds = render::milliseconds_since(run_start) / 1000.0;
    log::info("{} frames in {:.3f} s: {:.2f} frames/s ({})", frames.size(), seconds, frames.size() / seconds,
              !request.write ? std::string("nothing written")
                             : scene_read.output.writer_threads == 0
                                 ? std::string("written on the render thread")
                                 : std::to_string(scene_read.output.writer_threads) + " writer threads");
  }
}

}  // namespace littoral::app
