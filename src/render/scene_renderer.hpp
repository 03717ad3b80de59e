#pragma once
// The frame: what a scene needs, built in order. load_terrain() does the GL-free part (read and
// warp the DEM, build the reference mesh); SceneRenderer then draws every sensor of the scene
// with the passes the plan asks for (range always, visual when the scene wants it).

#include "core/scene.hpp"
#include "geo/scene_frame.hpp"
#include "geo/sensor_pose.hpp"
#include "output/frame_images.hpp"
#include "output/sidecar.hpp"
#include "render/reference_renderer.hpp"
#include "terrain/dem_reader.hpp"
#include "terrain/terrain_mesh.hpp"

#include <memory>
#include <vector>

namespace littoral::render {

struct TerrainScene {
  terrain::DemInfo dem;
  terrain::TerrainMesh mesh;
};

TerrainScene load_terrain(const Scene& scene, const geo::SceneFrame& frame);

struct SensorFrame {
  const SensorConfig* sensor = nullptr;
  geo::SensorPose pose;
  output::FrameImages images;
  output::RenderRecord record;
  FrameTimings timings;
};

class SceneRenderer {
 public:
  // Needs a current OpenGL 4.5 context; `scene`, `frame` and `terrain` must outlive it.
  SceneRenderer(const Scene& scene, const geo::SceneFrame& frame, const TerrainScene& terrain);

  SensorFrame render(const SensorConfig& sensor);
  std::vector<SensorFrame> render_all();

  ReferenceRenderer& reference() { return renderer_; }

 private:
  const Scene* scene_;
  const geo::SceneFrame* frame_;
  ReferenceRenderer renderer_;
  Lighting lighting_;
  output::RenderRecord record_template_;
};

}  // namespace littoral::render
