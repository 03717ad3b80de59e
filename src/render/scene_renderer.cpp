#include "render/scene_renderer.hpp"

#include "core/log.hpp"
#include "gl/gl_info.hpp"

namespace littoral::render {

TerrainScene load_terrain(const Scene& scene, const geo::SceneFrame& frame) {
  TerrainScene terrain;
  terrain.dem = terrain::probe_dem(scene.terrain, frame);
  const terrain::DemGrid grid = terrain::read_dem(scene.terrain, frame);
  terrain.mesh = terrain::build_terrain_mesh(grid, frame);
  log::info("reference mesh: {} vertices, {} triangles", terrain.mesh.vertex_count(),
            terrain.mesh.triangle_count());
  return terrain;
}

SceneRenderer::SceneRenderer(const Scene& scene, const geo::SceneFrame& frame,
                             const TerrainScene& terrain)
    : scene_(&scene),
      frame_(&frame),
      renderer_(terrain.mesh, scene.output.wants(ImageKind::kVisual)) {
  lighting_.sun_direction_enu = sun_direction_enu(scene.sun);
  const gl::GlInfo info = gl::query_gl_info();
  record_template_.renderer = "reference mesh";
  record_template_.gl_vendor = info.vendor;
  record_template_.gl_renderer = info.renderer;
  record_template_.gl_version = info.version;
  record_template_.triangles = renderer_.triangle_count();
}

SensorFrame SceneRenderer::render(const SensorConfig& sensor) {
  SensorFrame frame;
  frame.sensor = &sensor;
  frame.pose = geo::make_sensor_pose(*frame_, sensor);
  const SensorView view{geo::intrinsics_of(sensor), frame.pose, sensor.near_m, sensor.max_range_m};
  frame.images = renderer_.render(view, lighting_);
  if (!scene_->output.wants(ImageKind::kRange)) frame.images.range_m.clear();
  frame.timings = renderer_.last_timings();
  frame.record = record_template_;
  frame.record.render_time_ms = frame.timings.total_ms();
  log::info("sensor {}: {} x {} px in {:.1f} ms", sensor.name, sensor.width_px, sensor.height_px,
            frame.record.render_time_ms);
  return frame;
}

std::vector<SensorFrame> SceneRenderer::render_all() {
  std::vector<SensorFrame> frames;
  for (const SensorConfig& sensor : scene_->sensors) frames.push_back(render(sensor));
  return frames;
}

}  // namespace littoral::render
