#pragma once
// The scene: what a scene file says once it has been read and validated (scene_reader.hpp).
// Every key, its unit and valid range is documented in docs/scene-file.md.

#include "core/positions.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace littoral {

enum class VerticalDatum { kEllipsoid, kEgm96 };
enum class Resampling { kNearest, kBilinear, kCubic };
enum class ImageKind { kRange, kVisual, kMwir, kLwir };

// A rectangle in the scene frame (metres, x east, y north).
struct LocalWindow {
  double x_min_m = 0.0;
  double y_min_m = 0.0;
  double x_max_m = 0.0;
  double y_max_m = 0.0;
};

struct TerrainConfig {
  // Exactly one of dem and package. A DEM is read through GDAL; a package is what `littoral
  // prep` wrote (package/manifest.hpp), whose grid, datum and anchor are fixed.
  std::string dem;                      // absolute path, or a GDAL virtual path (/vsi...)
  std::optional<std::string> package;   // directory, http(s) URL or GDAL virtual path
  int band = 1;                         // 1-based raster band holding elevation
  std::optional<std::string> src_srs;   // CRS of the DEM when the file has none or a wrong one
  VerticalDatum vertical_datum = VerticalDatum::kEllipsoid;
  double height_offset_m = 0.0;         // added to every height after the datum conversion
  std::optional<double> resolution_m;   // grid spacing in the scene frame; default: native
  Resampling resampling = Resampling::kBilinear;
  std::optional<LocalWindow> window;    // default: the DEM's whole footprint
  // Land cover for the clipmap's prepared package (with a DEM): a class raster and the legend
  // (built-in name or CSV path) mapping its codes onto material classes.
  std::optional<std::string> lcc;
  std::optional<std::string> legend;
  // Sea for the package (with a DEM): a coarse topo-bathymetry grid that fills the water with
  // depths, and a water mask (0 land, 255 not covered, else water) that overrides the land cover.
  std::optional<std::string> bathymetry;
  std::optional<std::string> water_mask;
};

enum class TerrainRenderer { kClipmap, kReference };
// Which finer clipmap levels a high viewer skips (render/clipmap_renderer.hpp).
enum class LevelDrop { kNone, kPixel, kExtent };

struct RenderConfig {
  TerrainRenderer terrain = TerrainRenderer::kClipmap;
  int clipmap_n = 255;                  // samples a level side, 2^k - 1 in [63, 1023]
  std::optional<int> clipmap_levels;    // default: enough to cover the terrain from each sensor
  LevelDrop clipmap_level_drop = LevelDrop::kPixel;
  // Land levels from I/O threads within an upload budget per frame (clipmap/streamer.hpp)
  // instead of complete before each frame; `littoral fly` always streams.
  bool clipmap_streaming = false;
  int clipmap_upload_budget_kib = 2048;
  int clipmap_io_threads = 2;
};

// The infrared passes' atmosphere (lcc/infrared.hpp).
struct InfraredConfig {
  double air_temperature_k = 288.15;
  double sky_emissivity_mwir = 0.55;   // downwelling sky radiance / B_band(T_air)
  double sky_emissivity_lwir = 0.75;
  double extinction_mwir_per_km = 0.25;  // Beer-Lambert at sea level
  double extinction_lwir_per_km = 0.15;
  // Tables of transmission and path radiance over sensor altitude, target altitude and slant
  // range (radiometry/atmosphere.hpp) that replace Beer-Lambert in a band; absolute paths.
  std::optional<std::string> atmosphere_table_mwir;
  std::optional<std::string> atmosphere_table_lwir;
  // Latitude-longitude images of the sky's in-band radiance (radiometry/sky_map.hpp) that
  // replace the procedural clear sky (and sky_emissivity) in a band; absolute paths.
  std::optional<std::string> sky_map_mwir;
  std::optional<std::string> sky_map_lwir;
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

// A boat (src/vessel/): a faceted hull floating on the scene's sea (the [ocean]'s waves, else
// calm water at the sea level), moved by its own 6-DOF dynamics from scene.time_s on, and drawn
// in every pass. Body frame: x to the bow, y to port, z up, z = 0 the design waterline.
enum class HullShape { kBox, kWigley, kPlaning, kObj };

// A boat part's material for every sensor (issue 8, item 1): the row of the material class
// `base` (data/materials/materials.csv; default vessel_hull) with any of these replaced; an OBJ
// part's visual albedo, specular and shininess default to its .mtl's Kd, Ks and Ns. Checked
// against the hull's parts (and `base` against the classes) when the fleet is built.
struct BoatPartConfig {
  std::string part;                    // "hull", "deck" or an OBJ usemtl material
  std::string base = "vessel_hull";
  std::optional<std::array<double, 3>> albedo;
  std::optional<double> temperature_k, sun_heating_k, emissivity_mwir, emissivity_lwir,
      reflectance_1064, reflectance_1550, specular, shininess;
  int line = 0;                        // of the table in the scene file, for errors
};

// A hot spot on a boat (engine, exhaust): the surface near the body-frame point is heated
// towards temperature_k, T = T_part + (T_hot - T_part) exp(-d^2 / r^2) at distance d (the
// hottest spot where several overlap).
struct HotSpotConfig {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;  // body frame: x to the bow, y to port, z up
  double radius_m = 0.5;
  double temperature_k = 350.0;
};

struct BoatConfig {
  std::string name;                       // unique among the boats
  HullShape hull = HullShape::kWigley;
  std::filesystem::path obj;              // kObj: the mesh (metres, body frame)
  double length_m = 10.0;
  double beam_m = 3.0;
  double draft_m = 0.8;                   // design draft: below the waterline
  double freeboard_m = 1.0;               // above it
  double deadrise_deg = 15.0;             // planing hull: the V bottom's angle
  std::optional<double> mass_kg;          // default: floats at the design draft (box, Wigley)
  // Horizontal start: geodetic (height ignored) or the scene frame; the boat starts on the
  // still water at its design draft.
  std::variant<GeodeticPosition, LocalPosition> position;
  double heading_deg = 0.0;               // clockwise from north
  double speed_mps = 0.0;                 // initial speed ahead
  double max_thrust_n = 0.0;              // the stern thruster; 0: none
  double throttle = 0.0;                  // [-1, 1]
  double rudder_deg = 0.0;                // thrust deflected to port: the boat turns to starboard
  // A waypoint autopilot (vessel/autopilot.hpp) when non-empty: it sets throttle and rudder.
  std::vector<std::variant<GeodeticPosition, LocalPosition>> waypoints;
  double cruise_speed_mps = 5.0;
  double arrival_radius_m = 20.0;
  // The physics samples the water under the hull on a grid of this spacing once a step
  // (vessel/gridded_water.hpp); 0: at every vertex. Default: the hull's length / 20.
  std::optional<double> water_grid_m;
  std::vector<BoatPartConfig> parts;      // [[boat.part]]: materials other than vessel_hull
  std::vector<HotSpotConfig> hot_spots;   // [[boat.hot_spot]]
};

struct SunConfig {
  double azimuth_deg = 135.0;   // clockwise from true north
  double elevation_deg = 45.0;  // above the horizon
};

// A flash ladar at the sensor (src/ladar/): a Gaussian beam from the sensor position, a receiver
// of the sensor's pixels and field of view, the noise and detection model.
enum class LadarNoise { kGaussian, kPoisson };
enum class LadarReturn { kFirst, kStrongest, kLast };

struct LadarConfig {
  double wavelength_um = 1.064;
  double pulse_energy_mj = 10.0;
  double pulse_width_ns = 5.0;               // also the range gate: resolution c tau / 2
  std::optional<double> beam_sigma_deg;      // sigma1; default: fov_x / 6
  double beam_right_deg = 0.0;               // beam axis offset from the boresight, camera x
  double beam_up_deg = 0.0;                  // and camera y
  double aperture_m = 0.05;                  // receiver aperture diameter
  double optics_transmission = 1.0;
  double filter_width_nm = 1.0;              // receiver filter: passive background band
  double extinction_per_km = 0.1;            // Beer-Lambert at sea level (laser band)
  double scale_height_m = 1200.0;            // of the extinction (aerosol)
  std::optional<std::filesystem::path> atmosphere_table;  // CSV (radiometry/atmosphere.hpp)
  double default_reflectance = 0.3;          // Lambertian, where the terrain has no class
  LadarNoise noise = LadarNoise::kGaussian;
  double noise_sigma_w_m2 = 2.0e-8;          // sigma2: irradiance noise at the aperture
  double threshold_w_m2 = 1.0e-7;            // detection threshold on the total irradiance
  double range_sigma_m = 0.05;               // sigma3
  int subsamples = 1;                        // n x n G-buffer samples per detector
  LadarReturn range_return = LadarReturn::kFirst;
};

// A pose of a sensor's trajectory at a time (scene time, seconds).
struct Keyframe {
  double time_s = 0.0;
  std::variant<GeodeticPosition, LocalPosition> position;
  Attitude attitude;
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

struct SensorConfig {
  std::string name;  // unique; used in output file names
  int width_px = 640;
  int height_px = 480;
  double fov_x_deg = 60.0;  // full horizontal field of view of the pinhole camera
  double near_m = 1.0;      // nothing nearer than this is seen
  double max_range_m = 100000.0;  // nothing farther than this is seen
  // The fixed pose; with a trajectory, its first keyframe's.
  std::variant<GeodeticPosition, LocalPosition> position;
  Attitude attitude;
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

struct OutputConfig {
  std::vector<ImageKind> images{ImageKind::kRange, ImageKind::kVisual};
  bool exr = true;
  bool png = true;
  bool sidecar = true;
  std::optional<double> range_png_min_m;  // colour scale of the range preview; default: data
  std::optional<double> range_png_max_m;

  bool wants(ImageKind kind) const {
    for (const ImageKind image : images) {
      if (image == kind) return true;
    }
    return false;
  }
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
  FramesConfig frames;  // one frame at time_s unless the scene has a [frames] table
  OutputConfig output;
};

}  // namespace littoral
