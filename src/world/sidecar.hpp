#pragma once
// The JSON sidecar of a sensor's frame, assembled in one place: what was rendered (the scene, the
// sensor and its pose in every frame of geo/scene_frame.hpp — geodetic, local map frame, ENU,
// ECEF — so that a user can check the geometry with any tool), by what (the renderer's record),
// what the world was at the frame's time (the sea state, each boat's ground truth) and what the
// frame holds (channels, range statistics, the flash ladar's parameters and statistics).
// Deterministic: the same scene and frame give the same document (no timings, no counts that
// depend on what was rendered before, such as culled triangles: those go to --timings).

#include "geo/sensor_pose.hpp"
#include "ladar/ladar_summary.hpp"
#include "output/frame_images.hpp"
#include "scene/scene.hpp"
#include "world/world.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace littoral::world {

// What the frame renderer records of a frame besides its images.
struct RenderRecord {
  std::string renderer;  // e.g. "clipmap n=255 levels=4 + water pass"
  std::string gl_vendor;
  std::string gl_renderer;
  std::string gl_version;
  std::optional<double> land_cover_anisotropy;  // splatted land: its filtering (1: trilinear)
};

// The clipmap's land levels for the frame (clipmap/level_set.hpp, clipmap/range_error.hpp).
struct LevelsRecord {
  int finest_land_level = 0;
  double finest_land_cell_m = 0.0;
  bool on_footprint = false;
  double range_error_budget_m = 0.0;
  int dropped_by_budget = 0;
};

struct FrameRecord {
  const SensorConfig* sensor = nullptr;  // as posed for the frame
  int frame = 0;
  geo::SensorPose pose;
  const output::FrameImages* images = nullptr;
  RenderRecord render;
  std::optional<ladar::LadarSummary> ladar;  // a flash ladar's frame
  std::optional<LevelsRecord> levels;        // the land drawn by the clipmap
};

// The sidecar of `record`'s frame in `world` as it is at the frame's time.
nlohmann::json frame_sidecar(const World& world, const FrameRecord& record);

}  // namespace littoral::world
