#pragma once
// The plan: which subsystems a scene needs, which data it reads and which files it writes.
// Built from the scene alone (no I/O), so `littoral plan` and the tests that hold it are cheap;
// a subsystem that is not in the plan is never built. Later issues add their subsystems here.

#include "core/scene.hpp"

#include <string>
#include <vector>

namespace littoral {

struct PlannedSubsystem {
  std::string name;    // e.g. "pass.visual"
  std::string reason;  // why this scene needs it
};

struct PlannedData {
  std::string role;  // e.g. "elevation"
  std::string path;
};

struct PlannedSensor {
  std::string name;
  int width_px = 0;
  int height_px = 0;
  std::vector<ImageKind> passes;
  bool ladar = false;              // a flash ladar: G-buffer and signal model
  std::vector<std::string> files;  // written for frame 0, relative to the output directory
};

struct Plan {
  std::vector<PlannedSubsystem> subsystems;
  std::vector<PlannedData> data;
  std::vector<PlannedSensor> sensors;

  bool has_subsystem(const std::string& name) const;
  // The reason given for subsystem `name`; empty when the plan has none.
  std::string subsystem(const std::string& name) const;
};

Plan make_plan(const Scene& scene);

// Output file names: "<sensor>_<frame, 6 digits><suffix>", e.g. "nadir_000000_range.png".
std::string frame_file_name(const std::string& sensor, int frame, const std::string& suffix);

inline constexpr const char* kExrSuffix = ".exr";
inline constexpr const char* kRangePngSuffix = "_range.png";
inline constexpr const char* kVisualPngSuffix = "_visual.png";
inline constexpr const char* kSidecarSuffix = ".json";
inline constexpr const char* kMwirPngSuffix = "_mwir.png";
inline constexpr const char* kLwirPngSuffix = "_lwir.png";
inline constexpr const char* kLadarRangePngSuffix = "_ladar_range.png";
inline constexpr const char* kLadarIntensityPngSuffix = "_ladar_intensity.png";

}  // namespace littoral
