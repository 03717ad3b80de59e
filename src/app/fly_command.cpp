#include "app/commands.hpp"
#include "app/flight_controls.hpp"
#include "app/fly_log.hpp"
#include "app/fly_script.hpp"
#include "app/session.hpp"
#include "app/stop_signals.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "scene/scene_reader.hpp"
#include "gl/glfw_window.hpp"
#include "gl/objects.hpp"
#include "output/display_image.hpp"
#include "render/frame_renderer.hpp"

#include <chrono>
#include <cstdio>
#include <optional>

namespace littoral::app {
namespace {

// The scene as the flythrough draws it: the chosen sensor alone, free (no trajectory), with a
// ladar (the scene's, else the defaults) and every image, so that every mode is a key away.
Scene flight_scene(Scene scene, const std::string& sensor_name) {
  std::optional<SensorConfig> chosen;
  for (const SensorConfig& sensor : scene.sensors) {
    if (sensor_name.empty() || sensor.name == sensor_name) {
      chosen = sensor;
      break;
    }
  }
  if (!chosen) throw InputError("--sensor " + sensor_name + ": no sensor of that name in the scene");
  chosen->trajectory.clear();
  if (!chosen->ladar) chosen->ladar = LadarConfig{};
  scene.sensors = {*chosen};
  scene.output.images = {ImageKind::kRange, ImageKind::kVisual, ImageKind::kMwir, ImageKind::kLwir};
  scene.render.clipmap_streaming = true;   // a flythrough never waits on the terrain's I/O
  return scene;
}

// Shows an RGB8 image in the window: uploaded to a texture, blitted (scaled, rows flipped).
class Presenter {
 public:
  void show(const output::Rgb8Image& image, int window_width, int window_height) {
    if (image.width != width_ || image.height != height_) {
      width_ = image.width;
      height_ = image.height;
      texture_ = gl::Texture::create(GL_TEXTURE_2D);
      glTextureStorage2D(texture_.name(), 1, GL_RGB8, width_, height_);
      framebuffer_ = gl::Framebuffer::create();
      glNamedFramebufferTexture(framebuffer_.name(), GL_COLOR_ATTACHMENT0, texture_.name(), 0);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture_.name(), 0, 0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE,
                        image.rgb.data());
    glBlitNamedFramebuffer(framebuffer_.name(), 0, 0, 0, width_, height_, 0, window_height,
                           window_width, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }

 private:
  int width_ = 0, height_ = 0;
  gl::Texture texture_;
  gl::Framebuffer framebuffer_;
};

output::DisplayKind display_kind(FlyMode mode) {
  switch (mode) {
    case FlyMode::kRange: return output::DisplayKind::kRange;
    case FlyMode::kLadarRange: return output::DisplayKind::kLadarRange;
    case FlyMode::kLadarIntensity: return output::DisplayKind::kLadarIntensity;
    case FlyMode::kMwir: return output::DisplayKind::kMwir;
    case FlyMode::kLwir: return output::DisplayKind::kLwir;
    default: return output::DisplayKind::kVisual;
  }
}

std::vector<std::string> hud(const FlightControls& controls, const render::SensorFrame& f,
                             int levels, double frame_ms, double dt_s, const geo::SensorPose& pose) {
  char line[4][160];
  std::snprintf(line[0], sizeof line[0], "%s   frame %.1f ms (terrain %.1f, ladar %.1f)",
                std::string(to_string(controls.mode())).c_str(), frame_ms, f.timings.total_ms(),
                f.ladar_timings.total_ms);
  const double upload_kb = static_cast<double>(f.clipmap.upload_bytes) / 1024.0;
  std::snprintf(line[1], sizeof line[1], "clipmap: levels %d-%d of %d%s, upload %.1f kB (%.0f kB/s)",
                f.clipmap.first_level, levels - 1, levels,
                f.clipmap.detail_lowered || f.clipmap.water.detail_lowered ? " (streaming)" : "",
                upload_kb,
                dt_s > 0.0 ? upload_kb / dt_s : 0.0);
  std::snprintf(line[2], sizeof line[2], "%.5f N %.5f E %.0f m   heading %.0f pitch %.0f",
                pose.geodetic.lat_deg, pose.geodetic.lon_deg, pose.geodetic.height_m,
                controls.attitude().heading_deg, controls.attitude().pitch_deg);
  std::snprintf(line[3], sizeof line[3], "speed %.0f m/s%s   keys: WASD EQ drag = - H 1-6 P Esc",
                controls.speed_m_s(), controls.altitude_hold() ? ", altitude hold" : "");
  return {line[0], line[1], line[2], line[3]};
}

#ifdef LITTORAL_WITH_GLFW
FlightInput held_input(const gl::Window& window, const ScriptFrame* scripted, glm::dvec2 drag) {
  const auto held = [&](char key) {
    return scripted ? scripted->held.find(key) != std::string::npos : window.key_held(key);
  };
  FlightInput input;
  input.forward = held('W');
  input.back = held('S');
  input.left = held('A');
  input.right = held('D');
  input.up = held('E');
  input.down = held('Q');
  input.boost = scripted ? false : window.key_held(gl::kKeyShift);
  input.drag_px = drag;
  return input;
}
#endif

}  // namespace

void fly_command(const FlyRequest& request, std::ostream& out) {
#ifndef LITTORAL_WITH_GLFW
  (void)request;
  (void)out;
  throw RuntimeFailure("littoral was built without GLFW (LITTORAL_WITH_GLFW=OFF): no window");
#else
  std::optional<FlyScript> script;
  if (request.script) script = FlyScript::read(*request.script);
  Scene flown = flight_scene(read_scene(request.scene_file), request.sensor);
  const int scale = std::max(1, 640 / flown.sensors.front().width_px);
  const int width = flown.sensors.front().width_px * scale, height = flown.sensors.front().height_px * scale;
  const std::string title = "littoral fly: " + flown.name;
  gl::Window* window = nullptr;
  Session session(std::move(flown), [&]() -> std::unique_ptr<gl::Context> {
    std::unique_ptr<gl::Window> opened = gl::create_window(width, height, title, true);
    window = opened.get();
    return opened;
  }, request.quiet);
  const Scene& scene = session.scene();
  const SensorConfig& sensor = scene.sensors.front();
  const geo::SceneFrame& frame = session.world().frame();
  render::FrameRenderer& renderer = session.renderer();
  const int levels = session.plan().levels.land_levels.value_or(0);
  const LocalPosition start = frame.to_local(geo::make_sensor_pose(frame, sensor).geodetic);
  FlightControls controls(start, sensor.attitude);
  Presenter presenter;
  if (request.screenshots) std::filesystem::create_directories(*request.screenshots);

  FlyLog flight_log(request.timings);
  const StopSignals stop;
  auto last = std::chrono::steady_clock::now();
  const auto flight_start = last;
  int frames = 0;
  // The scene's time runs with the flight (the sea's waves), one frame behind the controls: each
  // frame's clock steps by the last frame's interval, so that the next frame's time is known
  // while this one draws and its sea is evaluated meanwhile (FrameRenderer::set_next_time).
  double clock_s = scene.time_s;
  double step_s = script ? 1.0 / 30.0 : 0.0;
  geo::SensorPose pose;
  for (bool flying = true; flying && !window->should_close() && !stop.received(); ++frames) {
    window->poll_events();
    ScriptFrame scripted;
    if (script && !script->next(scripted)) break;
    if (scripted.speed_m_s > 0.0) controls.set_speed(scripted.speed_m_s);
    std::vector<int> presses = script ? scripted.presses : window->take_key_presses();
    const glm::dvec2 drag = script ? scripted.drag_px : window->take_drag();
    bool screenshot = false;
    for (const int key : presses) {
      const FlyAction action = controls.press(key);
      flying = flying && action != FlyAction::kQuit;
      screenshot = screenshot || action == FlyAction::kScreenshot;
    }
    const auto now = std::chrono::steady_clock::now();
    const double dt = script ? 1.0 / 30.0
                             : std::min(0.1, std::chrono::duration<double>(now - last).count());
    last = now;
    clock_s += step_s;
    step_s = dt;
    renderer.set_next_time(clock_s + step_s);
    controls.advance(held_input(*window, script ? &scripted : nullptr, drag), dt);

    SensorConfig posed = sensor;
    posed.position = controls.position();
    posed.attitude = controls.attitude();
    const auto frame_start = std::chrono::steady_clock::now();
    const render::SensorFrame f = renderer.render(posed, frames, clock_s);
    pose = f.pose;
    const output::DisplayKind kind = display_kind(controls.mode());
    const int w = window->framebuffer_width(), h = window->framebuffer_height();
    const output::Rgb8Image image = output::display_image(
        f.images, kind, w, h,
        hud(controls, f, levels, render::milliseconds_since(frame_start), dt, pose),
        flown.output.infrared_display);
    presenter.show(image, w, h);
    window->swap_buffers();
    if (screenshot) {
      const std::filesystem::path dir = request.screenshots.value_or(".");
      char name[64];
      std::snprintf(name, sizeof name, "fly_%06d.png", frames);
      output::write_png(dir / name, image);
      out << (dir / name).string() << '\n';
    }
    const auto frame_end = std::chrono::steady_clock::now();
    flight_log.add(
        frames,
        {std::chrono::duration<double>(frame_end - flight_start).count(),
         std::chrono::duration<double, std::milli>(frame_end - frame_start).count(),
         f.clipmap.update_ms, f.ocean_ms, f.clipmap.first_level,
         f.clipmap.detail_lowered || f.clipmap.water.detail_lowered, resident_mb(), heap_mb(),
         gdal_cache_mb(), renderer.stream_counters().value_or(clipmap::StreamCounters{})});
  }
  if (const int signal = stop.received()) log::info("fly: {} received: the flight ends here", signal_name(signal));
  out << "flew " << frames << " frames; last pose " << pose.geodetic.lat_deg << " N "
      << pose.geodetic.lon_deg << " E " << pose.geodetic.height_m << " m, heading "
      << controls.attitude().heading_deg << '\n'
      << flight_log.summary();
#endif
}

}  // namespace littoral::app
