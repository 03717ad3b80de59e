#include "output/sidecar.hpp"

#include "core/scene_reader.hpp"
#include "core/version.hpp"
#include "output/frame_writer.hpp"

namespace littoral::output {
namespace {

using nlohmann::json;

json geodetic_json(const GeodeticPosition& position) {
  return {{"lat_deg", position.lat_deg}, {"lon_deg", position.lon_deg},
          {"height_m", position.height_m}};
}

json vector_json(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

json pose_json(const geo::SceneFrame& frame, const geo::SensorPose& pose,
               const Attitude& attitude) {
  const LocalPosition local = frame.to_local(pose.geodetic);
  return {
      {"geodetic", geodetic_json(pose.geodetic)},
      {"local_m", {{"x_m", local.x_m}, {"y_m", local.y_m}, {"z_m", local.z_m}}},
      {"enu_m", vector_json(pose.position_enu)},
      {"ecef_m", vector_json(frame.to_ecef(pose.geodetic))},
      {"attitude",
       {{"heading_deg", attitude.heading_deg},
        {"pitch_deg", attitude.pitch_deg},
        {"roll_deg", attitude.roll_deg}}},
      {"forward_enu", vector_json(pose.forward())},
      {"up_enu", vector_json(pose.camera_to_enu[1])},
  };
}

// What the terrain was: the package, or the DEM with its datum and offset (and land cover).
nlohmann::json terrain_record(const TerrainConfig& terrain) {
  if (terrain.package) return {{"package", *terrain.package}};
  nlohmann::json record = {{"dem", terrain.dem},
                           {"vertical_datum", to_string(terrain.vertical_datum)},
                           {"height_offset_m", terrain.height_offset_m}};
  if (terrain.lcc) record["lcc"] = *terrain.lcc;
  return record;
}

}  // namespace

json make_sidecar(const Scene& scene, const SensorConfig& sensor, int frame, double time_s,
                  const geo::SceneFrame& scene_frame, const geo::SensorPose& pose,
                  const RenderRecord& render, const FrameImages& images) {
  const geo::PinholeIntrinsics intrinsics{sensor.width_px, sensor.height_px, sensor.fov_x_deg};
  json channels = json::array();
  if (images.has_visual()) {
    channels.push_back({{"name", "R,G,B"}, {"unit", "linear relative radiance"}});
  }
  if (images.has_range()) {
    channels.push_back({{"name", "range"}, {"unit", "m"}, {"no_return", "NaN"}});
  }
  if (images.has_mwir()) {
    channels.push_back({{"name", "mwir"}, {"unit", "W m^-2 sr^-1"}, {"band_um", {3.0, 5.0}}});
  }
  if (images.has_lwir()) {
    channels.push_back({{"name", "lwir"}, {"unit", "W m^-2 sr^-1"}, {"band_um", {8.0, 12.0}}});
  }
  if (images.has_ladar()) {
    channels.push_back({{"name", "ladar.range"}, {"unit", "m"}, {"no_detection", "NaN"}});
    channels.push_back({{"name", "ladar.intensity"}, {"unit", "W/m^2 at the aperture"}});
    channels.push_back({{"name", "ladar.passive"}, {"unit", "W/m^2 at the aperture"}});
    channels.push_back({{"name", "ladar.valid"}, {"unit", "1: detected, 0: not"}});
    if (images.ladar.has_returns()) {
      for (const char* name : {"ladar.first", "ladar.strongest", "ladar.last"}) {
        channels.push_back({{"name", name}, {"unit", "m"}, {"no_detection", "NaN"}});
      }
    }
  }
  json document = {
      {"software", {{"name", "littoral"}, {"version", kVersion}, {"git", kGitDescribe}}},
      {"scene", {{"name", scene.name}, {"file", scene.source_file.string()}}},
      {"frame", frame},
      {"time_s", time_s},
      {"scenario", {{"frame_count", scene.frames.count}, {"rate_hz", scene.frames.rate_hz}}},
      {"seed", scene.seed},
      {"anchor", geodetic_json(scene.anchor)},
      {"frames",
       {{"local", "transverse Mercator at the anchor (x east, y north), z above the ellipsoid"},
        {"enu", "Cartesian east-north-up tangent frame at the anchor"},
        {"image", "row 0 at the top; pixel centres at (i + 0.5, j + 0.5)"}}},
      {"sensor",
       {{"name", sensor.name},
        {"width_px", sensor.width_px},
        {"height_px", sensor.height_px},
        {"fov_x_deg", sensor.fov_x_deg},
        {"fov_y_deg", intrinsics.fov_y_deg()},
        {"focal_length_px", intrinsics.focal_length_px()},
        {"near_m", sensor.near_m},
        {"max_range_m", sensor.max_range_m},
        {"pose", pose_json(scene_frame, pose, sensor.attitude)}}},
      {"sun", {{"azimuth_deg", scene.sun.azimuth_deg}, {"elevation_deg", scene.sun.elevation_deg}}},
      {"terrain", terrain_record(scene.terrain)},
      {"render",
       {{"renderer", render.renderer},
        {"gl_vendor", render.gl_vendor},
        {"gl_renderer", render.gl_renderer},
        {"gl_version", render.gl_version},
        {"gpu_bytes", render.gpu_bytes}}},
      {"channels", channels},
  };
  if (!render.ocean.is_null()) document["ocean"] = render.ocean;
  if (!render.boats.is_null()) document["boats"] = render.boats;
  if (images.has_range()) {
    const RangeStatistics statistics = range_statistics(images);
    document["range_statistics"] = {{"valid_pixels", statistics.valid_pixels},
                                    {"min_m", statistics.min_m},
                                    {"max_m", statistics.max_m},
                                    {"mean_m", statistics.mean_m}};
  }
  return document;
}

}  // namespace littoral::output
