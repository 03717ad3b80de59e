#pragma once
// The JSON sidecar of a frame: what was rendered, from where, by what. Positions are given in
// every frame of geo/scene_frame.hpp (geodetic, local map frame, ENU, ECEF) so that a user can
// check the geometry with any tool.

#include "core/scene.hpp"
#include "geo/scene_frame.hpp"
#include "geo/sensor_pose.hpp"
#include "output/frame_images.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace littoral::output {

struct RenderRecord {
  std::string renderer;  // e.g. "reference mesh"
  std::string gl_vendor;
  std::string gl_renderer;
  std::string gl_version;
  std::size_t triangles = 0;
  double render_time_ms = 0.0;  // draw and read back, GPU work finished
  std::size_t gpu_bytes = 0;    // GPU memory of the terrain renderer's buffers and textures
  nlohmann::json ocean;         // the sea state and cascades drawn; null: no ocean
  nlohmann::json boats;         // each boat's pose and velocity at the frame's time; null: none
};

// Deterministic: the same scene and frame give the same document (no timings, no counts that
// depend on what was rendered before, such as culled triangles: those go to --timings).
nlohmann::json make_sidecar(const Scene& scene, const SensorConfig& sensor, int frame, double time_s,
                            const geo::SceneFrame& scene_frame, const geo::SensorPose& pose,
                            const RenderRecord& render, const FrameImages& images);

}  // namespace littoral::output
