#pragma once
// The scene: what a scene file says once it has been read and validated (scene_reader.hpp).
// Every key, its unit and valid range is documented in docs/scene-file.md. Each module's part is
// that module's own parameter struct (terrain::DemSource, ladar::LadarConfig, vessel::BoatConfig,
// lcc::InfraredConfig, output::OutputConfig, geo::CameraConfig ...): the modules never see the
// scene, and only this layer maps the scene onto them.

#include "clipmap/level_drop.hpp"
#include "core/positions.hpp"
#include "geo/camera_config.hpp"
#include "geo/trajectory.hpp"
#include "ladar/ladar_config.hpp"
#include "lcc/infrared_config.hpp"
#include "output/output_config.hpp"
#include "points/points_config.hpp"
#include "terrain/dem_source.hpp"
#include "vessel/boat_config.hpp"
#include "vessel/fleet_puffs.hpp"
#include "wake/foam_patches.hpp"
#include "wake/wave_particles.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace littoral {

using clipmap::LevelDrop;
using geo::Keyframe;
using ladar::LadarConfig;
using ladar::LadarNoise;
using ladar::LadarReturn;
using lcc::InfraredConfig;
using output::ImageKind;
using output::OutputConfig;
using terrain::Resampling;
using terrain::VerticalDatum;
using vessel::BoatConfig;
using vessel::BoatPartConfig;
using vessel::HotSpotConfig;
using vessel::HullShape;

// The scene's terrain (docs/scene-file.md, "[terrain]"): a DEM read through GDAL (the fields of
// terrain::DemSource) or a package that `littoral prep` wrote (package/manifest.hpp), whose grid,
// datum and anchor are fixed; exactly one of dem and package.
struct TerrainConfig : terrain::DemSource {
  std::optional<std::string> package;   // directory, http(s) URL or GDAL virtual path
  // Land cover for the clipmap's prepared package (with a DEM): a class raster and the legend
  // (built-in name or CSV path) mapping its codes onto material classes.
  std::optional<std::string> lcc;
  std::optional<std::string> legend;
  // Sea for the package (with a DEM): a coarse topo-bathymetry grid that fills the water with
  // depths, and a water mask (0 land, 255 not covered, else water) that overrides the land cover.
  std::optional<std::string> bathymetry;
  std::optional<std::string> water_mask;
  // A DEM whose sea is 0 m, without bathymetry: the sea floor falls from the coast at this slope
  // to shelf_depth_m where the land cover says water (prep's shelf rule).
  std::optional<double> shelf_slope;
  double shelf_depth_m = 200.0;
};

enum class TerrainRenderer { kClipmap, kReference };

struct RenderConfig {
  TerrainRenderer terrain = TerrainRenderer::kClipmap;
  int clipmap_n = 255;                  // samples a level side, 2^k - 1 in [63, 1023]
  std::optional<int> clipmap_levels;    // default: enough to cover the terrain from each sensor
  LevelDrop clipmap_level_drop = LevelDrop::kPixel;
  // "auto": a sensor's levels centred on its footprint where that serves its pixels better
  // (clipmap/level_focus.hpp); "viewer": always on the sensor (Losasso & Hoppe's).
  bool clipmap_centre_auto = true;
  // The range-error budget, metres (clipmap/range_error.hpp): finer land levels are dropped
  // while a sensor's predicted p95 range error, with each level's largest height error, stays
  // within it; 0: the drop rule alone.
  double range_error_m = 0.5;
  // Land levels from I/O threads within an upload budget per frame (clipmap/streamer.hpp)
  // instead of complete before each frame; `littoral fly` always streams.
  bool clipmap_streaming = false;
  int clipmap_upload_budget_kib = 2048;
  int clipmap_io_threads = 2;
};

// The visual sky: a user's latitude-longitude image of its linear RGB radiance (relative units,
// 1 = a white Lambertian surface under a zenith sun) instead of the horizon-to-zenith gradient;
// the IR bands' skies are [infrared] keys.
struct SkyConfig {
  std::optional<std::string> visual_map;  // absolute path
};

// Land-cover splatting (lcc/region_texture.hpp, shaders/reference_terrain.frag): each class's
// tileable region, tiled every tile_m metres in world space and blended across class boundaries
// displaced by up to boundary_noise_cells cells. A region is synthesized from the material
// table unless a [[land_cover.region]] names an image for its class.
struct LandCoverRegion {
  std::string material;  // a material class name, checked when the renderer builds the regions
  std::string image;     // absolute path
  int line = 0;          // of the table in the scene file, for errors
};

struct LandCoverConfig {
  bool splat = true;  // false: hard class edges, class means (the untextured baseline)
  double tile_m = 64.0;
  int region_px = 128;
  double boundary_noise_cells = 0.75;
  // The largest anisotropy of the regions' and the boundary noise's filtering (1: trilinear).
  // On a GPU nearly free; on llvmpipe the largest cost of a grazing land view.
  int anisotropy = 8;
  std::vector<LandCoverRegion> regions;
};

// The sea (src/ocean/): FFT wave cascades drawn by the clipmap's water pass wherever the terrain
// package holds sea. A scene without an [ocean] table builds no ocean.
enum class OceanSpectrum { kJonswap, kPiersonMoskowitz, kPhillips, kTma };

struct OceanSceneConfig {
  OceanSpectrum spectrum = OceanSpectrum::kJonswap;
  double wind_speed_mps = 8.0;     // at 10 m (19.5 m for Pierson-Moskowitz); 0: a flat sea
  double wind_from_deg = 270.0;    // where the wind comes from, clockwise from north
  double fetch_km = 100.0;         // JONSWAP, TMA
  double gamma = 3.3;              // JONSWAP, TMA peak enhancement
  double spreading = 8.0;          // s of the cos^2s(theta / 2) directional spreading
  double phillips_amplitude = 1.0e-3;
  int fft_size = 256;              // samples a cascade side, a power of two in [64, 1024]
  int cascades = 2;
  std::optional<double> first_patch_m;  // default: ten peak wavelengths
  double choppiness = 1.0;         // lambda of the horizontal displacement
  std::vector<double> depth_bands_m{20.0, 6.0, 2.0};  // shallow-water cascades besides deep
  double breaking_ratio = 0.55;    // Hs <= ratio x depth in each band
  bool foam = true;
  double finest_cell_m = 1.0;      // the water pass's finest level spacing (at most)
  bool sea_beyond_data = true;     // the sea runs on beyond the package's extent
};

struct SunConfig {
  double azimuth_deg = 135.0;   // clockwise from true north
  double elevation_deg = 45.0;  // above the horizon
};

// A sensor on a boat's stabilised mount: at an offset in the boat's heading frame (x ahead,
// y to port, z up from the boat's waterline: it heaves with the boat) and turned with the
// boat's heading; the sensor's own heading is relative to the boat's, its pitch and roll to
// the horizon.
struct SensorFollow {
  std::string boat;
  double x_m = 0.0, y_m = 0.0, z_m = 10.0;
  int line = 0;  // of the follow table, for errors found later (an unknown boat)
};

// A sensor: a pinhole camera (geo::CameraConfig: size, field of view, clip distances and its
// fixed pose), optionally moving along keyframes, riding a boat, or carrying a flash ladar.
struct SensorConfig : geo::CameraConfig {
  std::string name;  // unique; used in output file names
  // Keyframes in increasing time, interpolated smoothly (geo/trajectory.hpp); empty: fixed.
  std::vector<Keyframe> trajectory;
  std::optional<LadarConfig> ladar;  // none: a passive sensor
  std::optional<SensorFollow> follow;  // on a boat; `position` is then its start, for planning
};

// The frames of a scenario: frame k at time scene.time_s + k / rate_hz, for k in [0, count).
struct FramesConfig {
  double rate_hz = 1.0;
  int count = 1;
  double time_of(double start_s, int frame) const { return start_s + frame / rate_hz; }
};

// [wakes]: wave particles behind the boats under way (wake/wave_particles.hpp) and their foam
// (wake/foam_patches.hpp), on unless the scene turns them off.
struct WakesSceneConfig {
  bool enabled = true;
  wake::WakeConfig particles;
  wake::FoamConfig foam;
  vessel::SprayConfig spray;  // bow spray and rooster tails (vessel/fleet_puffs.hpp)
};

// [[emitter]]: a plume or flare fixed to the scene (vessel/fleet_puffs.hpp): its place on the
// ground, its height above the sea level, what it launches (emitter.position_m's z is height_m).
struct FreeEmitterConfig {
  std::variant<GeodeticPosition, LocalPosition> place;
  emitters::EmitterConfig emitter;
};

struct Scene {
  std::filesystem::path source_file;  // absolute path of the scene file
  std::string name;
  std::uint64_t seed = 0;
  double time_s = 0.0;
  GeodeticPosition anchor;  // origin of the scene frame
  TerrainConfig terrain;
  RenderConfig render;
  SunConfig sun;
  InfraredConfig infrared;
  LandCoverConfig land_cover;
  SkyConfig sky;
  std::optional<OceanSceneConfig> ocean;
  std::vector<SensorConfig> sensors;
  std::vector<BoatConfig> boats;
  WakesSceneConfig wakes;
  std::vector<FreeEmitterConfig> emitters;
  FramesConfig frames;  // one frame at time_s unless the scene has a [frames] table
  OutputConfig output;
  points::PointsConfig points;  // output.points, output.points_crs, scene.epoch_utc
};

}  // namespace littoral
