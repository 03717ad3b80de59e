#include "app/commands.hpp"
#include "app/gl_platform.hpp"
#include "app/session.hpp"
#include "app/stop_signals.hpp"
#include "core/error.hpp"
#include "core/frame_selection.hpp"
#include "core/image_files.hpp"
#include "core/log.hpp"
#include "scene/scene_reader.hpp"
#include "data-prep/progress.hpp"
#include "output/atomic_files.hpp"
#include "output/file_names.hpp"
#include "output/frame_check.hpp"
#include "output/frame_queue.hpp"
#include "points/frame_points.hpp"
#include "points/height_raster.hpp"
#include "render/frame_renderer.hpp"
#include "world/sidecar.hpp"

#include <atomic>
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
             "water_triangles,fleet_ms,wakes_ms,regions_drawn,regions_culled,index_bytes,gpu_bytes,"
             "level_data_ms,predicted_range_error_m,ocean_ahead_ms\n";
  }
  Row row(int frame, double time_s, const render::SensorFrame& f, const render::FrameRenderer& renderer) const {
    if (!file_.is_open()) return {};
    std::ostringstream before, after;
    before << frame << ',' << time_s << ',' << f.sensor->name << ',' << f.timings.cpu_ms << ','
           << f.timings.draw_ms << ',' << f.timings.read_back_ms << ',' << f.ladar_timings.gbuffer_ms << ','
           << f.ladar_timings.signal_ms << ',';
    after << ',' << f.triangles << ',' << f.clipmap.water.levels_ms << ',' << f.ocean_ms << ','
          << f.clipmap.water.fields_ms << ',' << f.clipmap.water.draw.triangles << ',' << f.fleet_ms
          << ',' << f.clipmap.water.wakes_ms << ','
          << f.clipmap.regions_drawn + f.clipmap.water.draw.regions_drawn << ','
          << f.clipmap.regions_culled + f.clipmap.water.draw.regions_culled << ','
          << renderer.index_bytes() << ',' << renderer.gpu_bytes() << ',' << f.clipmap.level_data_ms
          << ',' << f.clipmap.range_error_m << ',' << f.ocean_ahead_ms << '\n';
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

void create_output_directory(const std::filesystem::path& out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error || !std::filesystem::is_directory(out_dir)) {
    throw RuntimeFailure("cannot create output directory " + out_dir.string() + ": " +
                         error.message());
  }
}

// The selected frames that --resume leaves to render: those with a file missing or incomplete.
std::vector<int> frames_left(const FrameRange& frames, const RenderRequest& request, const Plan& plan) {
  std::vector<int> left;
  std::vector<output::SensorFiles> sensors;
  for (const SensorPlan& sensor : plan.sensors) sensors.push_back({sensor.name, sensor.file_suffixes});
  std::string first_reason;
  for (int k = frames.begin; k < frames.end; ++k) {
    const output::FrameStatus status =
        request.resume ? output::check_frame(request.out_dir, sensors, k) : output::FrameStatus{};
    if (status.complete) continue;
    if (left.empty() && request.resume) first_reason = status.reason;
    left.push_back(k);
  }
  if (request.resume) {
    log::info("resume: {} of {} frames complete in {}{}", frames.size() - static_cast<int>(left.size()),
              frames.size(), request.out_dir.string(),
              left.empty() ? std::string() : "; rendering " + std::to_string(left.size()) + " from frame " +
                                                 std::to_string(left.front()) + " (" + first_reason + ")");
  }
  return left;
}

// What a run that stopped part way kept: "3 of 20 frames written, ...; the first frame not
// written is 7 (render again with --resume to finish)".
std::string frames_kept(const std::vector<int>& frames, std::size_t committed) {
  std::string message = std::to_string(committed) + " of " + std::to_string(frames.size()) +
                        " frames written, each one's files complete";
  if (committed < frames.size()) {
    message += "; the first frame not written is " + std::to_string(frames[committed]) +
               " (render again with --resume to finish)";
  }
  return message;
}

// A failure's message with what the run kept, the file names it staged under (".partial-...")
// replaced by their final ones, and the output's free space where it is nearly full.
[[noreturn]] void failed_after(const std::exception& error, const RenderRequest& request,
                               const std::vector<int>& frames, std::size_t committed) {
  std::string message = output::AtomicFileSet::final_names(error.what());
  std::error_code ignored;
  const std::filesystem::space_info space = std::filesystem::space(request.out_dir, ignored);
  constexpr std::uintmax_t kNearlyFull = 256u << 20;
  if (request.write && !ignored && space.available < kNearlyFull) {
    message += " (the output's file system has " + std::to_string(space.available >> 10) + " KiB free)";
  }
  message += "; " + frames_kept(frames, committed);
  if (dynamic_cast<const InputError*>(&error)) throw InputError(message);
  throw RuntimeFailure(message);
}

// Every sensor's frame k, rendered on the render thread with its sidecar and timing row.
std::shared_ptr<std::vector<SensorOutput>> render_frame(Session& session, int k, const TimingLog& timings,
                                                         std::set<std::string>& warned_oblique) {
  auto outputs = std::make_shared<std::vector<SensorOutput>>();
  render::FrameRenderer& renderer = session.renderer();
  for (const SensorConfig& sensor : session.scene().sensors) {
    SensorOutput& o = outputs->emplace_back();
    o.frame = renderer.render(sensor, k);
    o.sidecar = world::frame_sidecar(session.world(), renderer.frame_record(o.frame));
    o.time_s = session.world().time_s();
    o.timing = timings.row(k, o.time_s, o.frame, renderer);
    if (session.plan().geotiff.in && o.frame.images.has_range()) {
      warn_if_oblique(session.world().frame(), o.frame, warned_oblique);
    }
  }
  return outputs;
}

// The writing of the run's frames, one queue job a frame: staging every sensor's files (on a
// writer thread), then, once committed in frame order, the timing rows, the printed file list
// and the progress bar.
class FrameWriting {
 public:
  FrameWriting(const RenderRequest& request, Session& session, std::ostream& out, std::size_t frames)
      : request_(request), session_(session), out_(out), timings_(request.timings), frames_(frames),
        progress_(!request.quiet && frames > 1) {
    if (session.plan().points.in) {
      point_writer_.emplace(session.scene().points, session.world().frame(), session.world().boat_of_material());
    }
    progress_.begin("render " + std::to_string(frames) + " frames");
  }
  FrameWriting(const FrameWriting&) = delete;
  FrameWriting& operator=(const FrameWriting&) = delete;

  const TimingLog& timings() const { return timings_; }
  void end_progress() { progress_.end(); }
  std::size_t committed() const { return committed_; }

  output::FrameJob job(int k, std::shared_ptr<std::vector<SensorOutput>> outputs) {
    auto written = std::make_shared<std::vector<std::filesystem::path>>();
    output::FrameJob job;
    job.stage = [this, k, outputs, written](output::AtomicFileSet& files) {
      if (request_.write) stage(files, k, *outputs, *written);
    };
    job.committed = [this, outputs, written] {
      for (const SensorOutput& o : *outputs) timings_.add(o.timing, o.write_ms);
      for (const auto& path : *written) out_ << path.string() << '\n';
      ++committed_;
      progress_.update(static_cast<double>(committed_) / static_cast<double>(frames_));
    };
    return job;
  }

 private:
  void stage(output::AtomicFileSet& files, int k, std::vector<SensorOutput>& outputs,
             std::vector<std::filesystem::path>& written) const {
    for (SensorOutput& o : outputs) {
      const auto start = std::chrono::steady_clock::now();
      const render::SensorFrame& f = o.frame;
      points::SensorFrameFiles data{f.images, o.sidecar, geo::intrinsics_of(f.posed), f.pose, o.time_s};
      if (session_.plan().geotiff.in) data.height_frame = &session_.world().frame();
      const auto paths = points::write_sensor_frame(files, request_.out_dir, f.sensor->name, k, data,
                                                    session_.scene().output, point_writer_ ? &*point_writer_ : nullptr);
      written.insert(written.end(), paths.begin(), paths.end());
      o.write_ms = render::milliseconds_since(start);
    }
  }

  const RenderRequest& request_;
  Session& session_;
  std::ostream& out_;
  TimingLog timings_;
  std::optional<points::FramePointWriter> point_writer_;
  std::size_t frames_;
  prep::Progress progress_;
  std::atomic<std::size_t> committed_ = 0;
};

void log_frame_rate(const output::OutputConfig& output, bool write, std::size_t frames, double seconds) {
  const int writers = output.writer_threads;
  log::info("{} frames in {:.3f} s: {:.2f} frames/s ({})", frames, seconds, static_cast<double>(frames) / seconds,
            !write         ? std::string("nothing written")
            : writers == 0 ? std::string("written on the render thread")
                           : std::to_string(writers) + (writers == 1 ? " writer thread" : " writer threads"));
}

}  // namespace

// Everything that can fail on bad input (scene, frame selection, DEM, shaders, GL) happens
// before the output directory is touched. Each frame's files (every sensor's) are then written
// together or not at all, in frame order, by the scene's writer threads while the next frames
// render (output/frame_queue.hpp): a render that fails, or that SIGINT or SIGTERM stops, keeps
// the frames finished before it, and --resume renders only the frames not yet complete.
void render_command(const RenderRequest& request, std::ostream& out) {
  if (request.write && request.out_dir.empty()) throw InputError("littoral render: --out DIR is required (or --no-write)");
  if (request.resume && !request.write) throw InputError("littoral render: --resume needs --out DIR, not --no-write");
  Scene scene = read_scene(request.scene_file);
  const FrameRange selected = frames_to_render(scene, request);  // before preparing any terrain
  // The image library loads while the terrain and the GL context are prepared.
  if (request.write && selected.size() > 0) image_files::load_in_background();
  Session session(std::move(scene), [&] { return make_context(request.platform); }, request.quiet);
  if (request.write) create_output_directory(request.out_dir);
  if (selected.size() == 0) log::info("this shard has no frames to render");
  const std::vector<int> frames = frames_left(selected, request, session.plan());

  std::set<std::string> warned_oblique;  // sensors told once that their view is far from nadir
  FrameWriting writing(request, session, out, frames.size());
  const StopSignals stop;
  output::FrameQueue queue(session.scene().output.writer_threads, session.scene().output.queue_frames);
  const auto run_start = std::chrono::steady_clock::now();
  try {
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (stop.received()) break;
      const int k = frames[i];
      // The sea of the next frame is evaluated while this one draws (World::evaluate_ahead).
      session.renderer().set_next_frame(i + 1 < frames.size() ? std::optional<int>(frames[i + 1])
                                                              : std::nullopt);
      queue.submit(writing.job(k, render_frame(session, k, writing.timings(), warned_oblique)));
    }
    queue.finish();
    writing.end_progress();
  } catch (const std::exception& error) {
    try {
      queue.finish();  // a render that failed: the frames already queued are still written
    } catch (...) {  // a writer that failed: the error above, or a later one, already said so
    }
    // Bad input found before any frame was kept is reported as it is (--resume would not help).
    if (dynamic_cast<const InputError*>(&error) && writing.committed() == 0) throw;
    failed_after(error, request, frames, writing.committed());
  }
  if (writing.committed() > 0) {
    log_frame_rate(session.scene().output, request.write, writing.committed(),
                   render::milliseconds_since(run_start) / 1000.0);
  }
  if (const int signal = stop.received()) {
    throw Interrupted(signal, std::string(signal_name(signal)) + " received; " + frames_kept(frames, writing.committed()));
  }
}

}  // namespace littoral::app
