#include "app/commands.hpp"
#include "app/gl_platform.hpp"
#include "app/terrain_package.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/scene_reader.hpp"
#include "output/atomic_files.hpp"
#include "output/frame_writer.hpp"
#include "output/sidecar.hpp"
#include "render/scene_renderer.hpp"

#include <system_error>

namespace littoral::app {

// Everything that can fail on bad input (scene, DEM, shaders, GL) happens before the output
// directory is touched; all files are then written together or not at all.
void render_command(const std::filesystem::path& scene_file,
                    const std::filesystem::path& out_dir, Platform platform, bool quiet,
                    std::ostream& out) {
  const Scene scene = with_terrain_package(read_scene(scene_file), quiet);
  const geo::SceneFrame frame(scene.anchor);
  const render::TerrainScene terrain = render::load_terrain(scene, frame);
  const auto context = make_context(platform);
  render::SceneRenderer renderer(scene, frame, terrain);
  const std::vector<render::SensorFrame> frames = renderer.render_all();

  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error || !std::filesystem::is_directory(out_dir)) {
    throw RuntimeFailure("cannot create output directory " + out_dir.string() + ": " +
                         error.message());
  }
  constexpr int kFrame = 0;
  output::AtomicFileSet files;
  std::vector<std::filesystem::path> written;
  for (const render::SensorFrame& sensor_frame : frames) {
    const SensorConfig& sensor = *sensor_frame.sensor;
    nlohmann::json sidecar = output::make_sidecar(
        scene, sensor, kFrame, frame, sensor_frame.pose, sensor_frame.record, sensor_frame.images);
    if (!sensor_frame.ladar_record.is_null()) sidecar["ladar"] = sensor_frame.ladar_record;
    const auto paths = output::write_frame(files, out_dir, sensor.name, kFrame,
                                           sensor_frame.images, scene.output, sidecar);
    written.insert(written.end(), paths.begin(), paths.end());
  }
  files.commit();
  for (const auto& path : written) out << path.string() << '\n';
}

}  // namespace littoral::app
