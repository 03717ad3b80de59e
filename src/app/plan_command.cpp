#include "app/commands.hpp"
#include "app/session.hpp"
#include "scene/plan.hpp"
#include "scene/scene_reader.hpp"
#include "geo/scene_frame.hpp"
#include "geo/sensor_pose.hpp"
#include "ladar/ladar_summary.hpp"
#include "lcc/material_table.hpp"
#include "scene/terrain_cache.hpp"
#include "package/package_reader.hpp"
#include "terrain/dem_reader.hpp"

#include <cstdio>
#include <iomanip>

namespace littoral::app {
namespace {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void print_dem(const terrain::DemInfo& dem, std::ostream& out) {
  out << "    source: " << dem.width_px << " x " << dem.height_px << " px " << dem.data_type
      << ", " << dem.band_count << " band(s), CRS \"" << dem.crs_name << "\"";
  if (dem.nodata) out << ", nodata " << *dem.nodata;
  if (dem.scale != 1.0 || dem.offset != 0.0) {
    out << ", scale " << dem.scale << " offset " << dem.offset;
  }
  if (!dem.unit.empty()) out << ", unit " << dem.unit;
  out << "\n    native resolution near the anchor: " << fixed(dem.native_resolution_m, 3) << " m\n"
      << "    grid in the scene frame: " << dem.grid_width << " x " << dem.grid_height
      << " nodes at " << fixed(dem.spacing_m, 3) << " m over x [" << fixed(dem.window.x_min_m, 1)
      << ", " << fixed(dem.window.x_max_m, 1) << "] y [" << fixed(dem.window.y_min_m, 1) << ", "
      << fixed(dem.window.y_max_m, 1) << "] m\n"
      << "    reference mesh: at most "
      << 2 * static_cast<long long>(std::max(dem.grid_width - 1, 0)) *
             std::max(dem.grid_height - 1, 0)
      << " triangles\n";
}

void print_package(const package::TerrainPackage& package, std::ostream& out) {
  const package::PackageManifest& m = package.manifest();
  const package::LevelSize& full = m.levels.front();
  out << "    package: " << full.width_px << " x " << full.height_px << " cells at "
      << fixed(full.resolution_m, 3) << " m, " << m.levels.size() << " levels, heights above "
      << m.vertical_datum << (m.has_classes ? ", land-cover classes (" + m.legend + ")" : "")
      << '\n';
}

// What the ladar model derives from the sensor's table, and the range it reaches.
void print_ladar(const SensorConfig& sensor, const geo::SceneFrame& frame, std::ostream& out) {
  const ladar::SignalModel model(sensor, *sensor.ladar, lcc::MaterialTable::builtin());
  const geo::SensorPose pose = geo::make_sensor_pose(frame, sensor);
  const auto range =
      ladar::reference_detection_range_m(model, geo::intrinsics_of(sensor), pose.geodetic.height_m);
  out << "    ladar: " << fixed(sensor.ladar->wavelength_um, 3) << " um, peak power "
      << fixed(model.peak_power_w() / 1e6, 3) << " MW, beam sigma "
      << fixed(model.beam_sigma_rad() * 1e3, 2) << " mrad, range resolution "
      << fixed(model.range_resolution_m(), 2) << " m, " << sensor.ladar->subsamples << " x "
      << sensor.ladar->subsamples << " samples a detector\n"
      << "    ladar: a 30 % Lambertian plate on axis is detected "
      << (range ? "out to " + fixed(*range, 0) + " m" : std::string("nowhere in range")) << '\n';
}

// Whether the ocean is built: the package's sea cells, where the package can be read now.
void print_sea(const Scene& scene, const Plan& plan, std::ostream& out) {
  if (!scene.ocean) return;
  if (!plan.ocean.sea_cells) {
    out << "    sea: decided when the terrain package is prepared (no sea: no ocean)\n";
    return;
  }
  const std::uint64_t sea = *plan.ocean.sea_cells;
  out << "    sea: " << sea << " cells"
      << (sea > 0 ? ": the ocean and the water pass are built\n"
                  : ": the package holds no sea, no ocean will be built\n");
}

}  // namespace

void plan_command(const std::filesystem::path& scene_file, bool json, std::ostream& out) {
  const Scene scene = read_scene(scene_file);
  const Plan plan = plan_of(scene);
  if (json) {
    out << plan_json(plan).dump(2) << '\n';
    return;
  }
  const geo::SceneFrame frame(scene.anchor);
  out << "plan for scene \"" << scene.name << "\" (" << scene.source_file.string() << ")\n"
      << "anchor: " << fixed(scene.anchor.lat_deg, 6) << " deg N, "
      << fixed(scene.anchor.lon_deg, 6) << " deg E, " << fixed(scene.anchor.height_m, 1)
      << " m\n\nsubsystems:\n";
  const std::vector<Plan::Entry> entries = plan.entries();
  for (const Plan::Entry& entry : entries) {
    if (entry.decision.in) out << "  " << std::left << std::setw(24) << entry.name << entry.decision.reason << '\n';
  }
  out << "\nleft out:\n";
  for (const Plan::Entry& entry : entries) {
    if (!entry.decision.in) out << "  " << std::left << std::setw(24) << entry.name << entry.decision.reason << '\n';
  }
  out << "\ndata:\n";
  for (const PlannedData& data : plan.terrain.data) out << "  " << data.role << ": " << data.path << '\n';
  if (scene.terrain.package) {
    print_package(package::TerrainPackage::open(*scene.terrain.package), out);
  } else {
    // A package that prep makes gives src_srs only to a DEM without a CRS of its own; the
    // reference renderer reads the DEM with src_srs as given.
    TerrainConfig dem = scene.terrain;
    if (plan.terrain.prepare_package) dem.src_srs = terrain::prep_src_srs(dem.dem, dem.src_srs);
    print_dem(terrain::probe_dem(dem, frame), out);
  }
  print_sea(scene, plan, out);
  const FramesConfig& frames = scene.frames;
  out << "\nframes: " << frames.count;
  if (frames.count > 1) {
    out << " at " << fixed(frames.rate_hz, 3) << " Hz, t = " << fixed(scene.time_s, 3) << " to "
        << fixed(frames.time_of(scene.time_s, frames.count - 1), 3) << " s";
  } else {
    out << " at t = " << fixed(scene.time_s, 3) << " s";
  }
  out << " (each frame writes the files listed for frame 0)\n";
  out << "\nsensors:\n";
  for (const SensorPlan& sensor : plan.sensors) {
    out << "  " << sensor.name << ": " << sensor.width_px << " x " << sensor.height_px << " px, passes:";
    for (const PassKind pass : sensor.passes) out << ' ' << to_string(pass);
    out << "; images:";
    for (const ImageKind image : sensor.images) out << ' ' << to_string(image);
    if (sensor.ladar) out << " ladar";
    out << '\n';
    for (const SensorConfig& config : scene.sensors) {
      if (config.name != sensor.name) continue;
      if (!config.trajectory.empty()) {
        out << "    trajectory: " << config.trajectory.size() << " keyframes, t = "
            << fixed(config.trajectory.front().time_s, 3) << " to "
            << fixed(config.trajectory.back().time_s, 3) << " s\n";
      }
      if (config.follow) out << "    on boat " << config.follow->boat << "'s mount\n";
      if (config.ladar) print_ladar(config, frame, out);
    }
    out << "    writes:";
    for (const std::string& file : sensor.files) out << ' ' << file;
    out << '\n';
  }
}

}  // namespace littoral::app
