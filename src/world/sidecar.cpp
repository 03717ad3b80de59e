#include "world/sidecar.hpp"

#include "core/version.hpp"
#include "geo/camera_model.hpp"
#include "output/frame_writer.hpp"
#include "output/range_statistics.hpp"
#include "points/gps_time.hpp"
#include "points/points_config.hpp"
#include "scene/scene_reader.hpp"

#include <cmath>
#include <numbers>

namespace littoral::world {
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

// What the frame's point clouds are made with (the scene's output.points_crs and epoch, the
// GPS time, the boats' material codes), so that `littoral points` can make them later.
json points_record(const World& world, double time_s) {
  const points::PointsConfig& config = world.scene().points;
  json boats = json::array();
  const points::BoatOfMaterial of_material = world.boat_of_material();
  for (std::size_t code = 0; code < of_material.size(); ++code) {
    if (of_material[code] >= 0) boats.push_back({code, of_material[code]});
  }
  return {{"crs", points::to_string(config.crs)},
          {"epoch_utc", config.epoch_utc ? json(*config.epoch_utc) : json(nullptr)},
          {"gps_time_s", points::adjusted_gps_time(config.epoch_utc, time_s)},
          {"boat_of_material", boats}};
}

// A 4 x 4 transform, row by row.
json matrix_json(const glm::dmat4& m) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return rows;
}

// The camera as OpenCV and ROS consume it: CameraInfo's K, D, R, P and the camera-to-frame
// extrinsics in the scene's ENU frame, ECEF, the map frame and the anchor's UTM zone.
json camera_json(const geo::SceneFrame& frame, const geo::PinholeIntrinsics& intrinsics,
                 const geo::SensorPose& pose) {
  const geo::CameraInfo info = geo::camera_info(intrinsics);
  const geo::CameraExtrinsics e = geo::camera_extrinsics(frame, pose);
  return {{"convention",
           "OpenCV pinhole / ROS sensor_msgs/CameraInfo: camera x right, y down, z forward; pixel "
           "(u, v) centres at integer coordinates, (0, 0) the top-left pixel's centre; matrices "
           "row-major; extrinsics map camera coordinates to the frame's (p_frame = T p_camera)"},
          {"width", info.width},
          {"height", info.height},
          {"distortion_model", info.distortion_model},
          {"D", info.D},
          {"K", info.K},
          {"R", info.R},
          {"P", info.P},
          {"extrinsics",
           {{"enu", {{"frame", "east-north-up at the anchor"}, {"matrix", matrix_json(e.enu)}}},
            {"ecef", {{"frame", "EPSG:4978"}, {"matrix", matrix_json(e.ecef)}}},
            {"map",
             {{"frame", "the scene's transverse Mercator at the anchor: grid east, grid north, up"},
              {"matrix", matrix_json(e.map)}}},
            {"utm",
             {{"frame", "EPSG:" + std::to_string(e.utm_epsg) + " (UTM zone " + e.utm_zone +
                            "): grid east, grid north, height above the ellipsoid"},
              {"epsg", e.utm_epsg},
              {"matrix", matrix_json(e.utm)}}}}}};
}

// What the terrain was: the package, or the DEM with its datum and offset (and land cover).
json terrain_record(const TerrainConfig& terrain, const Plan& plan) {
  if (plan.terrain.package) return {{"package", *plan.terrain.package}};
  json record = {{"dem", terrain.dem},
                 {"vertical_datum", to_string(terrain.vertical_datum)},
                 {"height_offset_m", terrain.height_offset_m}};
  if (terrain.lcc) record["lcc"] = *terrain.lcc;
  return record;
}

// The sea state and the cascades and levels that draw it.
json ocean_record(const World& world) {
  const ocean::OceanSurface& surface = *world.ocean();
  const OceanSceneConfig& config = *world.scene().ocean;
  const Plan& plan = world.plan();
  json cascades = json::array();
  for (const ocean::CascadeSpec& spec : surface.specs()) {
    cascades.push_back({{"n", spec.n}, {"patch_m", spec.patch_m}, {"k_lo", spec.k_lo}, {"k_hi", spec.k_hi}});
  }
  const double spacing = world.package()->manifest().geotransform[1];
  return {{"spectrum", ocean::to_string(surface.config().sea.model)},
          {"wind_speed_mps", config.wind_speed_mps},
          {"wind_from_deg", config.wind_from_deg},
          {"significant_height_m", surface.band_significant_height(0)},
          {"peak_wavelength_m", ocean::peak_wavelength(surface.config().sea)},
          {"choppiness", config.choppiness},
          {"depth_bands_m", config.depth_bands_m},
          {"cascades", cascades},
          {"water_levels", plan.levels.levels.value_or(0)},
          {"finest_water_cell_m", spacing * std::ldexp(1.0, -plan.levels.water_finer)},
          {"sea_cells", plan.ocean.sea_cells.value_or(0)}};
}

// Ground truth for the frame: each boat's position, attitude, velocity and parts' codes.
json boats_record(const GroundTruth& truth) {
  json boats = json::array();
  for (const BoatTruth& b : truth.boats) {
    json codes = json::object();
    for (const auto& [part, code] : b.part_material_codes) codes[part] = code;
    boats.push_back({{"name", b.name},
                     {"local_m", vector_json(b.local_m)},
                     {"lat_deg", b.geodetic.lat_deg},
                     {"lon_deg", b.geodetic.lon_deg},
                     {"height_m", b.geodetic.height_m},
                     {"heading_deg", b.heading_deg},
                     {"pitch_deg", b.pitch_deg},
                     {"roll_deg", b.roll_deg},
                     {"velocity_mps", vector_json(b.velocity_mps)},
                     // The still water's depth the boat felt (null: deep water or no package data).
                     {"water_depth_m", b.water_depth_m ? json(*b.water_depth_m) : json(nullptr)},
                     {"part_material_codes", codes}});
    if (b.wake_particles) {
      boats.back()["wake_particles"] = *b.wake_particles;
      boats.back()["swept_volume_m3"] = *b.swept_volume_m3;
    }
    if (b.foam_area_m2) {
      boats.back()["foam_area_m2"] = *b.foam_area_m2;
      boats.back()["foam_patches"] = *b.foam_patches;
    }
    if (b.spray_puffs) {
      boats.back()["spray_puffs"] = *b.spray_puffs;
      boats.back()["spray_launched"] = *b.spray_launched;
      boats.back()["plume_puffs"] = *b.plume_puffs;
    }
  }
  return boats;
}

json wakes_record(const WakeTruth& w) {
  return {{"particles", w.particles},          {"volume_m3", w.volume_m3},
          {"launched_abs_m3", w.launched_abs_m3}, {"unlaunched_m3", w.unlaunched_m3},
          {"broken_m3", w.broken_m3},          {"split", w.split},
          {"died_shore", w.died_shore},        {"died_faded", w.died_faded},
          {"died_age", w.died_age},            {"died_budget", w.died_budget},
          {"foam", w.foam ? json{{"patches", w.foam->patches},
                                 {"laid_breaking", w.foam->laid_breaking},
                                 {"laid_trail", w.foam->laid_trail},
                                 {"died_faded", w.foam->died_faded},
                                 {"died_budget", w.foam->died_budget}}
                          : json(nullptr)}};
}

const char* noise_name(LadarNoise noise) {
  return noise == LadarNoise::kPoisson ? "poisson" : "gaussian";
}

const char* return_name(LadarReturn chosen) {
  switch (chosen) {
    case LadarReturn::kFirst: return "first";
    case LadarReturn::kStrongest: return "strongest";
    case LadarReturn::kLast: return "last";
  }
  return "?";
}

// The flash ladar: its parameters as configured, what the model derives, the frame's statistics.
json ladar_record(const ladar::LadarSummary& s) {
  const LadarConfig& c = s.config;
  json parameters = {{"wavelength_um", c.wavelength_um},
                     {"pulse_energy_mj", c.pulse_energy_mj},
                     {"pulse_width_ns", c.pulse_width_ns},
                     {"beam_sigma_deg", s.beam_sigma_rad * 180.0 / std::numbers::pi},
                     {"beam_right_deg", c.beam_right_deg},
                     {"beam_up_deg", c.beam_up_deg},
                     {"aperture_m", c.aperture_m},
                     {"optics_transmission", c.optics_transmission},
                     {"filter_width_nm", c.filter_width_nm},
                     {"default_reflectance", c.default_reflectance},
                     {"noise", noise_name(c.noise)},
                     {"noise_sigma_w_m2", c.noise_sigma_w_m2},
                     {"threshold_w_m2", c.threshold_w_m2},
                     {"range_sigma_m", c.range_sigma_m},
                     {"subsamples", c.subsamples},
                     {"range_return", return_name(c.range_return)}};
  if (c.sky_map) {
    parameters["sky_map"] = c.sky_map->string();
  } else {
    parameters["sky_emissivity"] = c.sky_emissivity ? json(*c.sky_emissivity) : json();
    parameters["sky_diffuse_ratio"] = c.sky_diffuse_ratio;
  }
  if (c.atmosphere_table) {
    parameters["atmosphere_table"] = c.atmosphere_table->string();
  } else {
    parameters["extinction_per_km"] = c.extinction_per_km;
    parameters["scale_height_m"] = c.scale_height_m;
  }
  const auto& range = s.detection_range_m_30pct_lambertian;
  return {{"parameters", parameters},
          {"derived",
           {{"peak_power_w", s.peak_power_w},
            {"beam_sigma_rad", s.beam_sigma_rad},
            {"on_axis_intensity_w_sr", s.on_axis_intensity_w_sr},
            {"beam_axis_enu", vector_json(s.beam_axis_enu)},
            {"range_resolution_m", s.range_resolution_m},
            {"aperture_area_m2", s.aperture_area_m2},
            {"sun_band_irradiance_w_m2", s.sun_band_irradiance_w_m2},
            {"air_band_radiance_w_m2_sr", s.air_band_radiance_w_m2_sr},
            {"sky_irradiance_level_w_m2", s.sky_irradiance_level_w_m2},
            {"detection_range_m_30pct_lambertian", range ? json(*range) : json()}}},
          {"statistics",
           {{"detected_pixels", s.detected_pixels},
            {"detected_fraction", s.detected_fraction},
            {"mean_intensity_w_m2", s.mean_intensity_w_m2},
            {"mean_passive_w_m2", s.mean_passive_w_m2},
            {"mean_passive_by_source_w_m2",
             {{"sun", s.mean_passive.sun},
              {"sky", s.mean_passive.sky},
              {"emission", s.mean_passive.emission},
              {"path", s.mean_passive.path}}}}}};
}

}  // namespace

json frame_sidecar(const World& world, const FrameRecord& record) {
  const Scene& scene = world.scene();
  const SensorConfig& sensor = *record.sensor;
  const output::FrameImages& images = *record.images;
  const geo::SceneFrame& scene_frame = world.frame();
  const geo::SensorPose& pose = record.pose;
  const RenderRecord& render = record.render;
  const int frame = record.frame;
  const double time_s = world.time_s();
  const geo::PinholeIntrinsics intrinsics = geo::intrinsics_of(sensor);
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
    for (const output::LadarChannel& channel : output::ladar_channels(images.ladar)) {
      json entry = {{"name", channel.name}, {"unit", channel.unit}};
      if (*channel.missing) entry["no_value"] = channel.missing;
      channels.push_back(std::move(entry));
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
        {"pose", pose_json(scene_frame, pose, sensor.attitude)},
        {"camera", camera_json(scene_frame, intrinsics, pose)}}},
      {"sun", {{"azimuth_deg", scene.sun.azimuth_deg}, {"elevation_deg", scene.sun.elevation_deg}}},
      {"terrain", terrain_record(scene.terrain, world.plan())},
      {"render",
       {{"renderer", render.renderer},
        {"gl_vendor", render.gl_vendor},
        {"gl_renderer", render.gl_renderer},
        {"gl_version", render.gl_version}}},
      {"channels", channels},
  };
  if (render.land_cover_anisotropy)
    document["render"]["land_cover_anisotropy"] = *render.land_cover_anisotropy;
  if (record.levels) {
    const LevelsRecord& l = *record.levels;
    document["render"]["land_levels"] = {{"finest_level", l.finest_land_level},
                                         {"finest_cell_m", l.finest_land_cell_m},
                                         {"centre", l.on_footprint ? "footprint" : "viewer"},
                                         {"range_error_budget_m", l.range_error_budget_m},
                                         {"dropped_by_budget", l.dropped_by_budget}};
  }
  if (world.ocean()) document["ocean"] = ocean_record(world);
  if (world.fleet() || world.puffs()) {
    const GroundTruth truth = world.ground_truth();
    if (world.fleet()) document["boats"] = boats_record(truth);
    if (truth.wakes) document["wakes"] = wakes_record(*truth.wakes);
    if (truth.puffs) {
      document["puffs"] = {{"alive", truth.puffs->alive}, {"emitters", truth.puffs->emitters},
                           {"dropped", truth.puffs->dropped}};
    }
  }
  if (record.ladar) {
    document["ladar"] = ladar_record(*record.ladar);
    document["points"] = points_record(world, time_s);
  }
  if (images.has_range()) {
    const output::RangeStatistics statistics = output::range_statistics(images);
    document["range_statistics"] = {{"valid_pixels", statistics.valid_pixels},
                                    {"min_m", statistics.min_m},
                                    {"max_m", statistics.max_m},
                                    {"mean_m", statistics.mean_m}};
  }
  return document;
}

}  // namespace littoral::world
