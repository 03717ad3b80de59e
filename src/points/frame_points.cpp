#include "points/frame_points.hpp"

#include "core/parallel.hpp"
#include "output/file_names.hpp"
#include "points/gps_time.hpp"
#include "points/height_raster.hpp"

#include <future>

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
  const auto stage = [&](const char* suffix, const PointFileLayout& layout) {
    written.push_back(directory / output::frame_file_name(sensor, frame, suffix));
    write_points_file(files.stage(written.back()), layout);
  };
  if (config_.las) stage(output::kPointsLasSuffix, las_layout(points, info));
  if (config_.ply) stage(output::kPointsPlySuffix, ply_layout(points, info));
  return written;
}

std::vector<std::filesystem::path> write_sensor_frame(output::AtomicFileSet& files, const std::filesystem::path& directory,
                                                      const std::string& sensor, int frame, const SensorFrameFiles& data,
                                                      const output::OutputConfig& output, const FramePointWriter* points) {
  std::future<std::vector<std::filesystem::path>> point_paths;
  if (points && data.images.has_ladar()) {
    point_paths = std::async(std::launch::async, [&] {
      const SerialOnThisThread serial;  // the images' encoders have the other cores
      const auto cloud = points->points(data.images.ladar, data.intrinsics, data.pose, data.time_s);
      return points->write(files, directory, sensor, frame, data.time_s, cloud);
    });
  }
  std::vector<std::filesystem::path> written = output::write_frame(files, directory, sensor, frame, data.images, output);
  if (data.height_frame && data.images.has_range()) {
    written.push_back(directory / output::frame_file_name(sensor, frame, output::kHeightTiffSuffix));
    const HeightRaster raster = height_raster(data.images.range_m, data.intrinsics, data.pose, *data.height_frame);
    write_height_geotiff(files.stage(written.back()), raster,
                         "littoral " + sensor + " frame " + std::to_string(frame) + ": mean height and range per cell");
  }
  if (point_paths.valid()) {  // (an exception above waits for the points in the future's destructor)
    const std::vector<std::filesystem::path> more = point_paths.get();
    written.insert(written.end(), more.begin(), more.end());
  }
  if (output.sidecar) written.push_back(output::write_sidecar(files, directory, sensor, frame, data.sidecar, written));
  return written;
}

}  // namespace littoral::points
