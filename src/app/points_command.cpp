// `littoral points FRAME... --out DIR`: the point clouds of ladar frames rendered earlier, from
// each frame's EXR (the ladar layer and its labels) and its sidecar (anchor, pose, camera, GPS
// time, the boats' material codes): the same bytes a render with output.points writes.

#include "app/commands.hpp"

#include "core/error.hpp"
#include "core/version.hpp"
#include "output/atomic_files.hpp"
#include "output/frame_reader.hpp"
#include "points/frame_points.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <memory>

namespace littoral::app {
namespace {

using nlohmann::json;

struct Frame {
  std::filesystem::path exr;
  std::string sensor;
  int index = 0;
  double time_s = 0.0;
  std::unique_ptr<geo::SceneFrame> scene_frame;
  geo::PinholeIntrinsics intrinsics;
  geo::SensorPose pose;
  points::PointsConfig config;
  points::BoatOfMaterial boats;
  output::LadarFrame images;
};

json read_sidecar(const std::filesystem::path& path, const std::filesystem::path& frame) {
  std::ifstream file(path);
  if (!file) throw InputError(frame.string() + ": no sidecar " + path.string() + " beside it");
  json sidecar = json::parse(file, nullptr, false);
  if (sidecar.is_discarded()) throw InputError(path.string() + ": not JSON");
  const json version = sidecar.value("/software/version"_json_pointer, json());
  if (version != kVersion) {
    throw InputError(path.string() + ": written by littoral " + version.dump() + ", this is " + kVersion +
                     " (render the frame again)");
  }
  if (!sidecar.contains("points")) throw InputError(path.string() + ": not a ladar frame (no points record)");
  return sidecar;
}

geo::SensorPose pose_of(const json& sensor) {
  geo::SensorPose pose;
  const json& g = sensor.at("pose").at("geodetic");
  pose.geodetic = {g.at("lat_deg"), g.at("lon_deg"), g.at("height_m")};
  const json& m = sensor.at("camera").at("extrinsics").at("enu").at("matrix");  // OpenCV axes
  for (int r = 0; r < 3; ++r) {
    pose.camera_to_enu[0][r] = m[r][0].get<double>();
    pose.camera_to_enu[1][r] = -m[r][1].get<double>();  // OpenGL's y up, z backwards
    pose.camera_to_enu[2][r] = -m[r][2].get<double>();
    pose.position_enu[r] = m[r][3].get<double>();
  }
  return pose;
}

Frame read_frame(const std::filesystem::path& given, const std::optional<std::string>& crs,
                 const PointsRequest& request) {
  std::filesystem::path stem = given;
  stem.replace_extension();
  Frame f;
  f.exr = std::filesystem::path(stem).concat(".exr");
  const std::filesystem::path sidecar_path = std::filesystem::path(stem).concat(".json");
  try {
    const json sidecar = read_sidecar(sidecar_path, given);
    const json& anchor = sidecar.at("anchor");
    f.scene_frame = std::make_unique<geo::SceneFrame>(
        GeodeticPosition{anchor.at("lat_deg"), anchor.at("lon_deg"), anchor.at("height_m")});
    const json& sensor = sidecar.at("sensor");
    f.sensor = sensor.at("name");
    f.index = sidecar.at("frame");
    f.time_s = sidecar.at("time_s");
    f.intrinsics = {sensor.at("width_px"), sensor.at("height_px"), sensor.at("fov_x_deg"),
                    sensor.at("camera").at("D").get<geo::DistortionCoefficients>()};
    f.pose = pose_of(sensor);
    const json& record = sidecar.at("points");
    const std::string crs_name = crs.value_or(record.at("crs").get<std::string>());
    const auto parsed = points::parse_crs(crs_name);
    if (!parsed || !points::crs_known(*parsed)) {
      throw InputError("--crs " + crs_name + ": expected utm, ecef, enu, local or EPSG:<code> known to PROJ");
    }
    f.config.crs = *parsed;
    f.config.las = request.las;
    f.config.ply = request.ply;
    if (!record.at("epoch_utc").is_null()) f.config.epoch_utc = record.at("epoch_utc").get<std::string>();
    f.boats.assign(256, -1);
    for (const json& pair : record.at("boat_of_material")) f.boats.at(pair.at(0).get<std::size_t>()) = pair.at(1);
  } catch (const json::exception& error) {
    throw InputError(sidecar_path.string() + ": not a littoral sidecar (" + error.what() + ")");
  }
  f.images = output::read_ladar_exr(f.exr);
  if (f.images.width != f.intrinsics.width_px || f.images.height != f.intrinsics.height_px) {
    throw InputError(f.exr.string() + ": " + std::to_string(f.images.width) + " x " +
                     std::to_string(f.images.height) + " px, its sidecar says otherwise");
  }
  return f;
}

}  // namespace

void points_command(const PointsRequest& request, std::ostream& out) {
  if (!request.las && !request.ply) throw InputError("--format: at least one of las, ply");
  std::vector<Frame> frames;  // all read and checked before anything is written
  for (const std::filesystem::path& path : request.frames) frames.push_back(read_frame(path, request.crs, request));
  std::error_code error;
  std::filesystem::create_directories(request.out_dir, error);
  if (error || !std::filesystem::is_directory(request.out_dir)) {
    throw RuntimeFailure("cannot create output directory " + request.out_dir.string() + ": " + error.message());
  }
  output::AtomicFileSet files;
  std::vector<std::filesystem::path> written;
  for (const Frame& f : frames) {
    const points::FramePointWriter writer(f.config, *f.scene_frame, f.boats);
    const auto cloud = writer.points(f.images.images, f.intrinsics, f.pose, f.time_s);
    const auto paths = writer.write(files, request.out_dir, f.sensor, f.index, f.time_s, cloud);
    written.insert(written.end(), paths.begin(), paths.end());
  }
  files.commit();
  for (const auto& path : written) out << path.string() << '\n';
}

}  // namespace littoral::app
