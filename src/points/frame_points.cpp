#include "points/frame_points.hpp"

#include "output/file_names.hpp"
#include "points/gps_time.hpp"

namespace littoral::points {

FramePointWriter::FramePointWriter(const PointsConfig& config, const geo::SceneFrame& frame,
                                   BoatOfMaterial boats)
    : config_(config), crs_(config.crs, frame), boats_(std::move(boats)) {}

std::vector<LadarPoint> FramePointWriter::points(const ladar::LadarImages& images,
                                                 const geo::PinholeIntrinsics& intrinsics,
                                                 const geo::SensorPose& pose, double time_s) const {
  return ladar_points(images, intrinsics, pose, crs_, adjusted_gps_time(config_.epoch_utc, time_s), boats_);
}

std::vector<std::filesystem::path> FramePointWriter::write(output::AtomicFileSet& files,
                                                           const std::filesystem::path& directory,
                                                           const std::string& sensor, int frame, double time_s,
                                                           const std::vector<LadarPoint>& points) const {
  PointFileInfo info;
  info.crs_wkt = crs_.wkt();
  info.crs_name = crs_.name();
  info.epoch = config_.epoch_utc ? "adjusted standard GPS time; scene time 0 = " + *config_.epoch_utc
                                 : "adjusted standard GPS time = scene time (scene time 0 = GPS 1e9 s, "
                                   "2011-09-14T01:46:25Z)";
  info.source_id = static_cast<std::uint16_t>(frame & 0xffff);
  info.sensor = sensor;
  info.frame = frame;
  info.gps_time_s = adjusted_gps_time(config_.epoch_utc, time_s);
  info.geographic = crs_.geographic();
  std::vector<std::filesystem::path> written;
  const auto stage = [&](const char* suffix, const std::vector<std::uint8_t>& bytes) {
    written.push_back(directory / output::frame_file_name(sensor, frame, suffix));
    write_bytes(files.stage(written.back()), bytes);
  };
  if (config_.las) stage(output::kPointsLasSuffix, las_bytes(points, info));
  if (config_.ply) stage(output::kPointsPlySuffix, ply_bytes(points, info));
  return written;
}

}  // namespace littoral::points
