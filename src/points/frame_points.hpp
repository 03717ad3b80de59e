#pragma once
// Writes a ladar frame's point clouds beside its other files (docs/outputs.md): the points of
// ladar_points.hpp in the scene's CRS, as `<sensor>_<frame>_points.las` and `_points.ply`,
// staged in the frame's AtomicFileSet so that they appear with the EXR and the sidecar or not
// at all. The same images give the same bytes, in a render or in `littoral points`.

#include "output/atomic_files.hpp"
#include "output/frame_writer.hpp"
#include "points/ladar_points.hpp"
#include "points/point_crs.hpp"
#include "points/point_files.hpp"
#include "points/points_config.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace littoral::points {

class FramePointWriter {
 public:
  // `frame` must outlive the writer. Throws InputError for a CRS PROJ does not know.
  FramePointWriter(const PointsConfig& config, const geo::SceneFrame& frame, BoatOfMaterial boats);

  const PointsConfig& config() const { return config_; }
  const PointTransform& crs() const { return crs_; }

  // The frame's points at scene time `time_s`.
  std::vector<LadarPoint> points(const ladar::LadarImages& images, const geo::PinholeIntrinsics& intrinsics,
                                 const geo::SensorPose& pose, double time_s) const;

  // Stages the files the config asks for into `files`; returns their final paths.
  std::vector<std::filesystem::path> write(output::AtomicFileSet& files, const std::filesystem::path& directory,
                                           const std::string& sensor, int frame, double time_s,
                                           const std::vector<LadarPoint>& points) const;

 private:
  PointsConfig config_;
  PointTransform crs_;
  BoatOfMaterial boats_;
};

// What `littoral render` writes for one sensor's frame: its images (output::write_frame); for
// a ladar frame when `points` is given, its point clouds, made and written on a second thread
// while the images are compressed (their cost hides behind the EXR's where a core is free);
// with `height_frame`, the range as a height raster (height_raster.hpp); and last the sidecar
// (when the scene writes one), which lists the others with their sizes (output::write_sidecar).
// Returns the final paths, the images first.
struct SensorFrameFiles {
  const output::FrameImages& images;
  const nlohmann::json& sidecar;
  const geo::PinholeIntrinsics& intrinsics;
  const geo::SensorPose& pose;
  double time_s = 0.0;
  const geo::SceneFrame* height_frame = nullptr;  // write the height raster in this frame
};
std::vector<std::filesystem::path> write_sensor_frame(output::AtomicFileSet& files, const std::filesystem::path& directory,
                                                      const std::string& sensor, int frame, const SensorFrameFiles& data,
                                                      const output::OutputConfig& output, const FramePointWriter* points);

}  // namespace littoral::points
