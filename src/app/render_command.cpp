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
#include "output/frame_writer.hpp"
#include "points/frame_points.hpp"
#include "points/height_raster.hpp"
#include "render/frame_renderer.hpp"
#include "world/sidecar.hpp"

#include <chrono>
#include <fstream>
#include <set>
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
             "water_triangles,fleet_ms,regions_drawn,regions_culled,index_bytes\n";
  }
  void add(int frame, double time_s, const render::SensorFrame& f, const render::FrameRenderer& renderer,
           double write_ms) {
    if (!file_.is_open()) return;
    file_ << frame << ',' << time_s << ',' << f.sensor->name << ',' << f.timings.cpu_ms << ','
          << f.timings.draw_ms << ',' << f.timings.read_back_ms << ','
          << f.ladar_timings.gbuffer_ms << ',' << f.ladar_timings.signal_ms << ',' << write_ms
          << ',' << f.triangles << ',' << f.clipmap.water.levels_ms << ',' << f.ocean_ms << ','
          << f.clipmap.water.fields_ms << ',' << f.clipmap.water.draw.triangles << ','
          << f.fleet_ms << ',' << f.clipmap.regions_drawn + f.clipmap.water.draw.regions_drawn << ','
          << f.clipmap.regions_culled + f.clipmap.water.draw.regions_culled << ','
          << renderer.index_bytes() << '\n';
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

// Stages the frame's range as a height raster; says once per sensor when its view is oblique.
std::filesystem::path write_height(output::AtomicFileSet& files, const std::filesystem::path& out_dir,
                                   const geo::SceneFrame& frame, const render::SensorFrame& f, int k,
                                   std::set<std::string>& warned) {
  constexpr double kNearNadirDeg = 30.0;
  const double off_nadir = points::off_nadir_deg(frame, f.pose);
  if (off_nadir > kNearNadirDeg && warned.insert(f.sensor->name).second) {
    log::warn(f.sensor->name + " looks " + std::to_string(static_cast<int>(off_nadir)) +
              " deg off nadir: its height rasters have holes behind relief and coarser cells far away");
  }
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
// together or not at all: a render that fails keeps the frames finished before the failure.
void render_command(const RenderRequest& request, std::ostream& out) {
  Scene scene = read_scene(request.scene_file);
  const FrameRange frames = frames_to_render(scene, request);  // before preparing any terrain
  Session session(std::move(scene), [&] { return make_context(request.platform); }, request.quiet);
  const Scene& scene_read = session.scene();
  render::FrameRenderer& renderer = session.renderer();
  create_output_directory(request.out_dir);
  TimingLog timings(request.timings);
  std::set<std::string> warned_oblique;  // sensors told once that their view is far from nadir
  std::optional<points::FramePointWriter> point_writer;
  if (session.plan().points.in) {
    point_writer.emplace(scene_read.points, session.world().frame(), session.world().boat_of_material());
  }
  if (frames.size() == 0) log::info("this shard has no frames to render");

  prep::Progress progress(!request.quiet && frames.size() > 1);
  progress.begin("render " + std::to_string(frames.size()) + " frames");
  for (int k = frames.begin; k < frames.end; ++k) {
    output::AtomicFileSet files;
    std::vector<std::filesystem::path> written;
    for (const SensorConfig& sensor : scene_read.sensors) {
      const render::SensorFrame f = renderer.render(sensor, k);
      const auto write_start = std::chrono::steady_clock::now();
      const nlohmann::json sidecar = world::frame_sidecar(session.world(), renderer.frame_record(f));
      const auto paths = output::write_frame(files, request.out_dir, sensor.name, k, f.images,
                                             scene_read.output, sidecar);
      written.insert(written.end(), paths.begin(), paths.end());
      if (point_writer && f.images.has_ladar()) {
        const double time_s = session.world().time_s();
        const auto cloud = point_writer->points(f.images.ladar, geo::intrinsics_of(f.posed), f.pose, time_s);
        const auto point_paths = point_writer->write(files, request.out_dir, sensor.name, k, time_s, cloud);
        written.insert(written.end(), point_paths.begin(), point_paths.end());
      }
      if (session.plan().geotiff.in && f.images.has_range()) {
        written.push_back(write_height(files, request.out_dir, session.world().frame(), f, k, warned_oblique));
      }
      timings.add(k, session.world().time_s(), f, renderer, render::milliseconds_since(write_start));
    }
    files.commit();
    for (const auto& path : written) out << path.string() << '\n';
    progress.update(static_cast<double>(k - frames.begin + 1) / frames.size());
  }
  progress.end();
}

}  // namespace littoral::app
