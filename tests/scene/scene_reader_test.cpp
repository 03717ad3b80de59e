// Scene validation: one named case per class of bad input. Each must be a SceneError whose
// message names the file, the line, the dotted key, the value and what was expected.

#include "core/error.hpp"
#include "scene/scene_reader.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace littoral {
namespace {

using ::testing::HasSubstr;

std::filesystem::path scenes_dir() { return test::source_dir() / "tests/scene/scenes"; }

std::string read_file(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The minimal scene with `from` replaced by `to` (first occurrence), written next to the
// original so that relative paths still resolve.
std::filesystem::path edited_scene(const std::string& case_name, const std::string& from,
                                   const std::string& to) {
  std::string text = read_file(scenes_dir() / "minimal.toml");
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::filesystem::path path = scenes_dir() / (".edited-" + case_name + ".toml");
  std::ofstream(path) << text;
  return path;
}

int line_of(const std::filesystem::path& path, const std::string& needle) {
  std::istringstream lines(read_file(path));
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.find(needle) != std::string::npos) return number;
  }
  return -1;
}

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  const char* key;          // dotted key the error names
  const char* line_needle;  // text on the line the error must point at
  std::vector<const char*> message_parts;
};

class SceneValidationTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(SceneValidationTest, NamesFileLineKeyValueAndExpectation) {
  const BadCase& c = GetParam();
  const std::filesystem::path path = edited_scene(c.name, c.from, c.to);
  try {
    read_scene(path);
    FAIL() << "no error for " << c.name;
  } catch (const SceneError& error) {
    EXPECT_EQ(error.key(), c.key);
    EXPECT_EQ(error.line(), line_of(path, c.line_needle)) << error.what();
    const std::string message = error.what();
    EXPECT_THAT(message, HasSubstr(path.string() + ":" + std::to_string(error.line()) + ":"));
    for (const char* part : c.message_parts) EXPECT_THAT(message, HasSubstr(part));
  }
  std::filesystem::remove(path);
}

// One case a line or two, as the table reads best.
// clang-format off
const BadCase kBadCases[] = {
    {"point_format", "[[sensor]]", "[output]\npoints = [\"laz\"]\n\n[[sensor]]", "output.points", "points =",
     {"a list drawn from \"las\", \"ply\""}},
    {"point_crs_unknown", "[[sensor]]", "[output]\npoints_crs = \"EPSG:999999\"\n\n[[sensor]]",
     "output.points_crs", "points_crs", {"EPSG:999999", "in PROJ's EPSG registry"}},
    {"exr_compression_lossy", "[[sensor]]", "[output]\nexr_compression = \"pxr24\"\n\n[[sensor]]",
     "output.exr_compression", "exr_compression", {"pxr24", "none", "zips", "piz"}},
    {"png_compression_out_of_range", "[[sensor]]", "[output]\npng_compression = 10\n\n[[sensor]]",
     "output.png_compression", "png_compression", {"10", "9"}},
    {"queue_shallower_than_writers", "[[sensor]]", "[output]\nwriter_threads = 4\nqueue_frames = 2\n\n[[sensor]]",
     "output.queue_frames", "queue_frames", {"= 2", "at least writer_threads (4)"}},
    {"epoch_not_utc", "name = \"minimal\"\n", "name = \"minimal\"\nepoch_utc = \"2026-06-21 10:00\"\n",
     "scene.epoch_utc", "epoch_utc", {"a UTC instant \"YYYY-MM-DDThh:mm:ssZ\" from 1980-01-06 on"}},
    {"lens_too_strong", "name = \"camera\"", "name = \"camera\"\ndistortion = { k1 = -3.0 }",
     "sensor[0].distortion", "distortion", {"whose image border undistorts"}},
    {"unknown_key_with_suggestion", "[terrain]\n", "[terrain]\nresolutoin_m = 30.0\n",
     "terrain.resolutoin_m", "resolutoin_m",
     {"unknown key 'terrain.resolutoin_m'", "did you mean 'terrain.resolution_m'?"}},
    {"unknown_table", "[[sensor]]", "[sunn]\nazimuth_deg = 3.0\n\n[[sensor]]", "sunn", "[sunn]",
     {"unknown key 'sunn'", "did you mean 'sun'?"}},
    {"wrong_type", "name = \"camera\"", "name = \"camera\"\nwidth_px = \"wide\"",
     "sensor[0].width_px", "width_px", {"= \"wide\"", "expected an integer in [1, 16384], not a string"}},
    {"negative_size", "name = \"camera\"", "name = \"camera\"\nheight_px = -480",
     "sensor[0].height_px", "height_px", {"= -480", "an integer in [1, 16384]"}},
    {"latitude_beyond_90", "lat_deg = 36.958, lon_deg = -3.459, height_m = 0.0",
     "lat_deg = 91.5, lon_deg = -3.459, height_m = 0.0", "scene.anchor.lat_deg", "anchor",
     {"= 91.5", "expected a number in [-90, 90] degrees"}},
    {"not_a_number", "height_m = 4000.0", "height_m = nan", "sensor[0].position.height_m",
     "height_m = nan", {"= nan", "expected a finite number"}},
    {"infinite", "name = \"camera\"", "name = \"camera\"\nmax_range_m = inf",
     "sensor[0].max_range_m", "max_range_m", {"= inf", "a finite number"}},
    {"float_for_integer", "name = \"camera\"", "name = \"camera\"\nwidth_px = 64.5",
     "sensor[0].width_px", "width_px", {"= 64.5", "an integer"}},
    {"missing_file", "cnig_mdt_lanjaron_25m.tif", "no_such_dem.tif", "terrain.dem", "dem =",
     {"no_such_dem.tif", "no such file", "an elevation raster"}},
    {"missing_required_key", "name = \"camera\"\n", "", "sensor[0].name", "[[sensor]]",
     {"table [sensor[0]] has no key 'name'"}},
    {"misspelled_choice", "[terrain]\n", "[terrain]\nresampling = \"bilinaer\"\n",
     "terrain.resampling", "resampling", {"= \"bilinaer\"", "did you mean \"bilinear\"?"}},
    {"zero_field_of_view", "name = \"camera\"", "name = \"camera\"\nfov_x_deg = 0",
     "sensor[0].fov_x_deg", "fov_x_deg", {"= 0", "(0, 170] degrees"}},
    {"max_range_inside_near", "name = \"camera\"",
     "name = \"camera\"\nnear_m = 50.0\nmax_range_m = 10.0", "sensor[0].max_range_m",
     "max_range_m", {"= 10.0", "beyond near_m"}},
    {"both_position_forms", "height_m = 4000.0", "height_m = 4000.0, x_m = 3.0",
     "sensor[0].position", "position =", {"either {lat_deg, lon_deg, height_m} or {x_m, y_m, z_m}"}},
    {"bad_sensor_name", "name = \"camera\"", "name = \"my camera\"", "sensor[0].name",
     "name = \"my camera\"", {"letters, digits"}},
    {"empty_window", "[terrain]\n",
     "[terrain]\nwindow = { x_min_m = 5.0, y_min_m = 0.0, x_max_m = 5.0, y_max_m = 10.0 }\n",
     "terrain.window.x_max_m", "window", {"a value above x_min_m"}},
    {"shelf_too_steep", "[terrain]\n", "[terrain]\nshelf_slope = 2.0\n", "terrain.shelf_slope",
     "shelf_slope", {"= 2", "(0, 1] metres a metre"}},
    {"shelf_and_bathymetry", "[terrain]\n",
     "[terrain]\nshelf_slope = 0.02\nbathymetry = \"../../../data/hawaii/etopo5_npacific_hawaii_0to360.nc\"\n",
     "terrain.shelf_slope", "shelf_slope", {"no terrain.bathymetry as well"}},
    {"dem_and_package", "[terrain]\n", "[terrain]\npackage = \"package-dir\"\n", "terrain.dem",
     "dem =", {"either terrain.dem or terrain.package"}},
    {"package_without_manifest", "dem = \"../../../data/lanjaron/cnig_mdt_lanjaron_25m.tif\"",
     "package = \"no-such-package\"", "terrain.package", "package =",
     {"no manifest.json in", "no-such-package"}},
    {"dem_key_with_package", "dem = \"../../../data/lanjaron/cnig_mdt_lanjaron_25m.tif\"",
     "package = \"package-dir\"\nresampling = \"cubic\"", "terrain.resampling", "resampling",
     {"applies to terrain.dem"}},
    {"window_with_clipmap", "[terrain]\n",
     "[terrain]\nwindow = { x_min_m = 0.0, y_min_m = 0.0, x_max_m = 5.0, y_max_m = 10.0 }\n",
     "terrain.window", "window", {"render.terrain = \"reference\""}},
    {"clipmap_size", "[[sensor]]", "[render]\nclipmap_n = 100\n\n[[sensor]]", "render.clipmap_n",
     "clipmap_n", {"= 100", "2^k - 1"}},
    {"lcc_without_legend", "[terrain]\n", "[terrain]\nlcc = \"../../../data/lanjaron/clc2018_lanjaron_25m.tif\"\n",
     "terrain.lcc", "lcc =", {"together with terrain.legend"}},
    {"legend_without_lcc", "[terrain]\n", "[terrain]\nlegend = \"corine\"\n", "terrain.legend",
     "legend =", {"terrain.lcc as well"}},
    {"unknown_renderer", "[[sensor]]", "[render]\nterrain = \"clipmpa\"\n\n[[sensor]]",
     "render.terrain", "terrain = ", {"did you mean \"clipmap\"?"}},
    {"keyframes_out_of_order", "name = \"camera\"\nposition = { lat_deg = 36.958, lon_deg = -3.459, height_m = 4000.0 }",
     "name = \"camera\"\n[[sensor.keyframe]]\ntime_s = 5.0\nposition = { x_m = 0.0, y_m = 0.0, z_m = 900.0 }\n"
     "[[sensor.keyframe]]\ntime_s = 2.0\nposition = { x_m = 9.0, y_m = 0.0, z_m = 900.0 }\n",
     "sensor[0].keyframe[1].time_s", "time_s = 2.0", {"= 2.0", "a time after the previous keyframe's 5"}},
    {"keyframes_and_fixed_pose", "height_m = 4000.0 }",
     "height_m = 4000.0 }\n[[sensor.keyframe]]\ntime_s = 5.0\nposition = { x_m = 0.0, y_m = 0.0, z_m = 900.0 }\n",
     "sensor[0].position", "position = { lat", {"no fixed pose in a sensor with [[sensor.keyframe]]"}},
    {"frames_too_short", "[[sensor]]", "[frames]\nrate_hz = 10.0\nduration_s = 0.01\n\n[[sensor]]",
     "frames.duration_s", "duration_s", {"= 0.01", "1 to 1e7 frames at rate_hz = 10"}},
    {"ladar_subsamples", "height_m = 4000.0 }",
     "height_m = 4000.0 }\n[sensor.ladar]\nsubsamples = 16\n", "sensor[0].ladar.subsamples",
     "subsamples", {"= 16", "an integer in [1, 8]"}},
    {"ladar_beam_wider_than_view", "height_m = 4000.0 }",
     "height_m = 4000.0 }\nfov_x_deg = 10.0\n[sensor.ladar]\nbeam_sigma_deg = 20.0\n",
     "sensor[0].ladar.beam_sigma_deg", "beam_sigma_deg", {"= 20.0", "fov_x_deg = 10"}},
    {"ladar_noise_model", "height_m = 4000.0 }",
     "height_m = 4000.0 }\n[sensor.ladar]\nnoise = \"poison\"\n", "sensor[0].ladar.noise",
     "noise =", {"did you mean \"poisson\"?"}},
    {"ladar_missing_table", "height_m = 4000.0 }",
     "height_m = 4000.0 }\n[sensor.ladar]\natmosphere_table = \"modtran.csv\"\n",
     "sensor[0].ladar.atmosphere_table", "atmosphere_table", {"no such file", "modtran.csv"}},
    {"ladar_sky_emissivity", "height_m = 4000.0 }",
     "height_m = 4000.0 }\n[sensor.ladar]\nsky_emissivity = 1.5\n", "sensor[0].ladar.sky_emissivity",
     "sky_emissivity", {"= 1.5", "[0, 1]"}},
    {"ladar_missing_sky_map", "height_m = 4000.0 }",
     "height_m = 4000.0 }\n[sensor.ladar]\nsky_map = \"sky.exr\"\n", "sensor[0].ladar.sky_map",
     "sky_map", {"no such file", "sky.exr"}},
    {"ir_fixed_without_range", "[[sensor]]", "[output]\nir_gain = \"fixed\"\n\n[[sensor]]",
     "output.ir_gain", "ir_gain", {"ir_fixed_range_k"}},
    {"ir_range_without_fixed", "[[sensor]]", "[output]\nir_fixed_range_k = [300.0, 280.0]\n\n[[sensor]]",
     "output.ir_fixed_range_k", "ir_fixed_range_k", {"two rising temperatures"}},
    {"land_cover_region_px", "[[sensor]]", "[land_cover]\nregion_px = 100\n\n[[sensor]]",
     "land_cover.region_px", "region_px", {"= 100", "a power of two in [8, 1024]"}},
    {"land_cover_anisotropy", "[[sensor]]", "[land_cover]\nanisotropy = 32\n\n[[sensor]]",
     "land_cover.anisotropy", "anisotropy", {"= 32", "an integer in [1, 16]"}},
    {"land_cover_missing_image", "[[sensor]]",
     "[[land_cover.region]]\nclass = \"grassland\"\nimage = \"grass.png\"\n\n[[sensor]]",
     "land_cover.region[0].image", "image", {"no such file", "grass.png"}},
    {"boat_part_unknown", "[[sensor]]",
     "[[boat]]\nname = \"b\"\nhull = \"box\"\nposition = { x_m = 0.0, y_m = 0.0 }\n[[boat.part]]\nname = \"mast\"\n\n[[sensor]]",
     "boat.part.name", "[[boat.part]]", {"= 'mast'", "boat 'b' has no such part", "\"hull\", \"deck\""}},
    {"boat_part_base", "[[sensor]]",
     "[[boat]]\nname = \"b\"\nhull = \"box\"\nposition = { x_m = 0.0, y_m = 0.0 }\n[[boat.part]]\nname = \"deck\"\nbase = \"teak\"\n\n[[sensor]]",
     "boat.part.base", "[[boat.part]]", {"= 'teak'", "a material class name"}},
    {"wakes_wavelengths_crossed", "[[sensor]]", "[wakes]\nmin_wavelength_m = 50.0\nmax_wavelength_m = 20.0\n\n[[sensor]]",
     "wakes.max_wavelength_m", "max_wavelength_m", {"= 20", "more than min_wavelength_m = 50"}},
    {"wakes_no_directions", "[[sensor]]", "[wakes]\ndirections = 0\n\n[[sensor]]",
     "wakes.directions", "directions", {"= 0", "an integer in [1, 256]"}},
    {"wakes_foam_forever", "[[sensor]]", "[wakes]\nfoam_decay_s = 0.0\n\n[[sensor]]",
     "wakes.foam_decay_s", "foam_decay_s", {"= 0", "seconds"}},
    {"ocean_fft_size", "[[sensor]]", "[ocean]\nfft_size = 300\n\n[[sensor]]", "ocean.fft_size",
     "fft_size", {"= 300", "a power of two from 64 to 1024"}},
    {"ocean_depth_band", "[[sensor]]", "[ocean]\ndepth_bands_m = [20.0, -3.0]\n\n[[sensor]]",
     "ocean.depth_bands_m", "depth_bands_m", {"numbers, each a number in [0.1, 1000] metres"}},
    {"ocean_spectrum", "[[sensor]]", "[ocean]\nspectrum = \"jonswop\"\n\n[[sensor]]",
     "ocean.spectrum", "spectrum", {"did you mean \"jonswap\"?"}},
    {"ocean_wind", "[[sensor]]", "[ocean]\nwind_speed_mps = 80\n\n[[sensor]]",
     "ocean.wind_speed_mps", "wind_speed_mps", {"= 80", "[0, 60] m/s"}},
    {"boat_obj_without_mass", "[[sensor]]",
     "[[boat]]\nname = \"b\"\nhull = \"../../../data/demo/skiff.obj\"\nposition = { x_m = 0.0, y_m = 0.0 }\n\n[[sensor]]",
     "boat[0].hull", "hull =", {"an OBJ hull together with mass_kg"}},
    {"boat_position_both", "[[sensor]]",
     "[[boat]]\nname = \"b\"\nhull = \"box\"\nposition = { x_m = 0.0, lat_deg = 1.0 }\n\n[[sensor]]",
     "boat[0].position", "position =", {"either {lat_deg, lon_deg} or {x_m, y_m}"}},
    {"boat_throttle", "[[sensor]]",
     "[[boat]]\nname = \"b\"\nhull = \"box\"\nthrottle = 2.0\nposition = { x_m = 0.0, y_m = 0.0 }\n\n[[sensor]]",
     "boat[0].throttle", "throttle", {"= 2.0", "[-1, 1]"}},
    {"boat_waypoints_without_thrust", "[[sensor]]",
     "[[boat]]\nname = \"b\"\nhull = \"box\"\nposition = { x_m = 0.0, y_m = 0.0 }\n[[boat.waypoint]]\nx_m = 10.0\ny_m = 0.0\n\n[[sensor]]",
     "boat[0].waypoint", "[[boat.waypoint]]", {"max_thrust_n above 0"}},
    {"boat_part_albedo", "[[sensor]]",
     "[[boat]]\nname = \"b\"\nhull = \"box\"\nposition = { x_m = 0.0, y_m = 0.0 }\n[[boat.part]]\nname = \"deck\"\nalbedo = [0.5, 0.5]\n\n[[sensor]]",
     "boat[0].part[0].albedo", "albedo", {"three numbers in [0, 1]"}},
    {"boat_part_twice", "[[sensor]]",
     "[[boat]]\nname = \"b\"\nhull = \"box\"\nposition = { x_m = 0.0, y_m = 0.0 }\n[[boat.part]]\nname = \"deck\"\n[[boat.part]]\nname = 'deck'\n\n[[sensor]]",
     "boat[0].part[1].name", "name = 'deck'", {"two [[boat.part]] tables"}},
    {"boat_plume_velocity", "[[sensor]]",
     "[[boat]]\nname = \"b\"\nhull = \"box\"\nposition = { x_m = 0.0, y_m = 0.0 }\n[[boat.plume]]\nx_m = 0.0\ny_m = 0.0\nz_m = 1.0\nvelocity_mps = [1.0, 2.0]\n\n[[sensor]]",
     "boat[0].plume[0].velocity_mps", "velocity_mps", {"three numbers"}},
    {"emitter_without_position", "[[sensor]]", "[[emitter]]\nheight_m = 3.0\n\n[[sensor]]",
     "emitter[0].position", "[[emitter]]", {"{lat_deg, lon_deg} or {x_m, y_m}"}},
    {"emitter_rate", "[[sensor]]", "[[emitter]]\nposition = { x_m = 0.0, y_m = 0.0 }\nrate_hz = 0.0\n\n[[sensor]]",
     "emitter[0].rate_hz", "rate_hz", {"= 0", "puffs a second"}},
    {"boat_hot_spot_temperature", "[[sensor]]",
     "[[boat]]\nname = \"b\"\nhull = \"box\"\nposition = { x_m = 0.0, y_m = 0.0 }\n[[boat.hot_spot]]\nx_m = 0.0\ny_m = 0.0\nz_m = 1.0\nradius_m = 0.5\ntemperature_k = 3000.0\n\n[[sensor]]",
     "boat[0].hot_spot[0].temperature_k", "temperature_k", {"= 3000.0", "(150, 2000] kelvin"}},
    {"follow_unknown_boat", "name = \"camera\"\nposition = { lat_deg = 36.958, lon_deg = -3.459, height_m = 4000.0 }",
     "name = \"camera\"\nfollow = { boat = \"ghost\" }", "sensor[0].follow.boat", "follow =",
     {"= \"ghost\"", "the name of a [[boat]]"}},
    {"terrain_missing_bathymetry", "[terrain]\n", "[terrain]\nbathymetry = \"gebco.nc\"\n",
     "terrain.bathymetry", "bathymetry", {"no such file", "gebco.nc"}},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(BadInput, SceneValidationTest, ::testing::ValuesIn(kBadCases),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(SceneReaderTest, ReadsEveryKey) {
  const Scene scene = read_scene(scenes_dir() / "every_key.toml");
  EXPECT_EQ(scene.name, "every-key");
  EXPECT_EQ(scene.seed, 42u);
  EXPECT_DOUBLE_EQ(scene.time_s, 12.5);
  EXPECT_EQ(scene.points.epoch_utc, "2026-06-21T10:00:00Z");
  EXPECT_TRUE(scene.points.las && scene.points.ply && scene.points.geotiff);
  EXPECT_EQ(scene.points.crs.epsg, 25830);
  EXPECT_EQ(scene.sensors.front().distortion, (std::array<double, 5>{-0.1, 0.01, 0.001, -0.001, 0.0}));
  EXPECT_DOUBLE_EQ(scene.anchor.height_m, 10.0);
  EXPECT_FALSE(scene.wakes.enabled);
  EXPECT_EQ(scene.wakes.particles.max_particles, 150000u);
  EXPECT_DOUBLE_EQ(scene.wakes.particles.launch_interval_s, 0.25);
  EXPECT_EQ(scene.wakes.particles.directions, 12);
  EXPECT_DOUBLE_EQ(scene.wakes.particles.min_wavelength_m, 0.5);
  EXPECT_DOUBLE_EQ(scene.wakes.particles.max_wavelength_m, 300.0);
  EXPECT_DOUBLE_EQ(scene.wakes.particles.eddy_viscosity_m2_s, 0.02);
  EXPECT_DOUBLE_EQ(scene.wakes.particles.min_volume_m3, 0.002);
  EXPECT_DOUBLE_EQ(scene.wakes.particles.max_age_s, 120.0);
  EXPECT_DOUBLE_EQ(scene.wakes.particles.radius_wavelengths, 1.5);
  EXPECT_FALSE(scene.wakes.foam.enabled);
  EXPECT_DOUBLE_EQ(scene.wakes.foam.decay_s, 30.0);
  EXPECT_DOUBLE_EQ(scene.wakes.foam.diffusivity_m2_s, 0.1);
  EXPECT_DOUBLE_EQ(scene.wakes.foam.wind_drift, 0.035);
  EXPECT_DOUBLE_EQ(scene.wakes.foam.breaking_depth_m, 0.03);
  EXPECT_DOUBLE_EQ(scene.wakes.foam.trail_speed_mps, 5.0);
  EXPECT_DOUBLE_EQ(scene.wakes.foam.min_coverage, 0.02);
  EXPECT_EQ(scene.wakes.foam.max_patches, 80000u);
  EXPECT_EQ(scene.terrain.src_srs, "EPSG:3042");
  EXPECT_EQ(scene.terrain.vertical_datum, VerticalDatum::kEgm96);
  EXPECT_EQ(scene.terrain.resampling, Resampling::kCubic);
  EXPECT_DOUBLE_EQ(*scene.terrain.resolution_m, 50.0);
  ASSERT_TRUE(scene.terrain.window.has_value());
  EXPECT_DOUBLE_EQ(scene.terrain.window->y_max_m, 1500.0);
  EXPECT_TRUE(std::filesystem::path(scene.terrain.dem).is_absolute());
  ASSERT_EQ(scene.sensors.size(), 4u);
  ASSERT_TRUE(scene.sensors[3].follow.has_value());
  EXPECT_EQ(scene.sensors[3].follow->boat, "tug");
  EXPECT_DOUBLE_EQ(scene.sensors[3].follow->z_m, 8.0);
  EXPECT_DOUBLE_EQ(scene.sensors[3].attitude.pitch_deg, -15.0);
  // It starts where its boat starts, for the plan.
  EXPECT_DOUBLE_EQ(std::get<GeodeticPosition>(scene.sensors[3].position).lat_deg, 36.95);
  EXPECT_DOUBLE_EQ(scene.sensors[0].attitude.roll_deg, 2.0);
  EXPECT_TRUE(scene.sensors[0].trajectory.empty());
  ASSERT_EQ(scene.sensors[2].trajectory.size(), 2u);
  EXPECT_DOUBLE_EQ(scene.sensors[2].trajectory[1].time_s, 30.0);
  EXPECT_TRUE(std::holds_alternative<LocalPosition>(scene.sensors[2].trajectory[1].position));
  EXPECT_DOUBLE_EQ(scene.sensors[2].attitude.pitch_deg, -20.0);  // the first keyframe's
  EXPECT_DOUBLE_EQ(scene.frames.rate_hz, 5.0);
  EXPECT_EQ(scene.frames.count, 10);
  EXPECT_TRUE(std::holds_alternative<GeodeticPosition>(scene.sensors[0].position));
  ASSERT_TRUE(std::holds_alternative<LocalPosition>(scene.sensors[1].position));
  EXPECT_DOUBLE_EQ(std::get<LocalPosition>(scene.sensors[1].position).y_m, -200.0);
  EXPECT_EQ(scene.sensors[1].width_px, 640);  // default
  EXPECT_FALSE(scene.output.wants(ImageKind::kVisual));
  EXPECT_FALSE(scene.output.png);
  EXPECT_DOUBLE_EQ(*scene.output.range_png_max_m, 9000.0);
  EXPECT_EQ(scene.output.infrared_display.gain, output::InfraredGain::kFixed);
  EXPECT_DOUBLE_EQ(scene.output.infrared_display.fixed_min_k, 275.0);
  EXPECT_DOUBLE_EQ(scene.output.infrared_display.fixed_max_k, 315.0);
  EXPECT_EQ(scene.output.exr_compression, output::ExrCompression::kPiz);
  EXPECT_EQ(scene.output.png_compression, 6);
  EXPECT_EQ(scene.output.writer_threads, 2);
  EXPECT_EQ(scene.output.queue_frames, 3);
  EXPECT_EQ(scene.render.terrain, TerrainRenderer::kReference);
  EXPECT_EQ(scene.render.clipmap_n, 511);
  EXPECT_EQ(scene.render.clipmap_levels, 7);
  EXPECT_EQ(scene.render.clipmap_level_drop, LevelDrop::kExtent);
  EXPECT_FALSE(scene.render.clipmap_centre_auto);
  EXPECT_DOUBLE_EQ(scene.render.range_error_m, 1.5);
  EXPECT_TRUE(scene.render.clipmap_streaming);
  EXPECT_EQ(scene.render.clipmap_upload_budget_kib, 512);
  EXPECT_EQ(scene.render.clipmap_io_threads, 3);
  EXPECT_EQ(scene.terrain.legend, "corine");
  EXPECT_TRUE(std::filesystem::path(*scene.terrain.lcc).is_absolute());
  ASSERT_TRUE(scene.sensors[0].ladar.has_value());
  const LadarConfig& ladar = *scene.sensors[0].ladar;
  EXPECT_DOUBLE_EQ(ladar.wavelength_um, 1.55);
  EXPECT_DOUBLE_EQ(*ladar.beam_sigma_deg, 7.0);
  EXPECT_EQ(ladar.noise, LadarNoise::kPoisson);
  EXPECT_EQ(ladar.range_return, LadarReturn::kStrongest);
  EXPECT_EQ(ladar.subsamples, 2);
  EXPECT_TRUE(ladar.atmosphere_table->is_absolute());
  EXPECT_DOUBLE_EQ(*ladar.sky_emissivity, 0.6);
  EXPECT_DOUBLE_EQ(ladar.sky_diffuse_ratio, 0.2);
  EXPECT_TRUE(ladar.sky_map->is_absolute());
  EXPECT_FALSE(scene.sensors[1].ladar.has_value());
  EXPECT_TRUE(std::filesystem::path(*scene.terrain.bathymetry).is_absolute());
  EXPECT_TRUE(scene.terrain.water_mask.has_value());
  ASSERT_TRUE(scene.ocean.has_value());
  const OceanSceneConfig& ocean = *scene.ocean;
  EXPECT_EQ(ocean.spectrum, OceanSpectrum::kTma);
  EXPECT_DOUBLE_EQ(ocean.wind_speed_mps, 12.0);
  EXPECT_EQ(ocean.fft_size, 128);
  EXPECT_TRUE(std::filesystem::path(*scene.infrared.atmosphere_table_lwir).is_absolute());
  EXPECT_TRUE(scene.infrared.atmosphere_table_mwir.has_value());
  EXPECT_TRUE(std::filesystem::path(*scene.infrared.sky_map_lwir).is_absolute());
  EXPECT_TRUE(scene.infrared.sky_map_mwir.has_value());
  EXPECT_TRUE(std::filesystem::path(*scene.sky.visual_map).is_absolute());
  EXPECT_TRUE(scene.land_cover.splat);
  EXPECT_DOUBLE_EQ(scene.land_cover.tile_m, 32.0);
  EXPECT_EQ(scene.land_cover.region_px, 64);
  EXPECT_DOUBLE_EQ(scene.land_cover.boundary_noise_cells, 0.7);
  EXPECT_EQ(scene.land_cover.anisotropy, 2);
  ASSERT_EQ(scene.land_cover.regions.size(), 1u);
  EXPECT_EQ(scene.land_cover.regions[0].material, "broadleaf_forest");
  EXPECT_TRUE(std::filesystem::path(scene.land_cover.regions[0].image).is_absolute());
  EXPECT_GT(scene.land_cover.regions[0].line, 0);
  EXPECT_EQ(ocean.cascades, 3);
  EXPECT_EQ(ocean.depth_bands_m, (std::vector<double>{15.0, 4.0}));
  EXPECT_FALSE(ocean.foam);
  EXPECT_DOUBLE_EQ(*ocean.first_patch_m, 400.0);
  EXPECT_DOUBLE_EQ(ocean.finest_cell_m, 2.0);
  EXPECT_FALSE(ocean.sea_beyond_data);
  ASSERT_EQ(scene.boats.size(), 3u);
  EXPECT_EQ(scene.boats[1].hull, HullShape::kPlaning);
  EXPECT_DOUBLE_EQ(scene.boats[1].deadrise_deg, 20.0);
  EXPECT_EQ(scene.boats[0].hull, HullShape::kBox);
  EXPECT_DOUBLE_EQ(*scene.boats[0].mass_kg, 90000.0);
  EXPECT_DOUBLE_EQ(scene.boats[0].rudder_deg, 5.0);
  EXPECT_TRUE(std::holds_alternative<GeodeticPosition>(scene.boats[0].position));
  ASSERT_EQ(scene.boats[0].waypoints.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<LocalPosition>(scene.boats[0].waypoints[1]));
  EXPECT_DOUBLE_EQ(scene.boats[0].cruise_speed_mps, 4.0);
  EXPECT_DOUBLE_EQ(scene.boats[0].arrival_radius_m, 30.0);
  EXPECT_DOUBLE_EQ(*scene.boats[0].water_grid_m, 0.5);
  EXPECT_FALSE(scene.boats[1].water_grid_m);
  ASSERT_EQ(scene.boats[0].parts.size(), 1u);
  const BoatPartConfig& deck = scene.boats[0].parts[0];
  EXPECT_EQ(deck.part, "deck");
  EXPECT_EQ(deck.base, "bare_rock");
  EXPECT_EQ(*deck.albedo, (std::array<double, 3>{0.6, 0.55, 0.5}));
  EXPECT_DOUBLE_EQ(*deck.temperature_k, 305.0);
  EXPECT_DOUBLE_EQ(*deck.sun_heating_k, 12.0);
  EXPECT_DOUBLE_EQ(*deck.emissivity_mwir, 0.88);
  EXPECT_DOUBLE_EQ(*deck.emissivity_lwir, 0.93);
  EXPECT_DOUBLE_EQ(*deck.reflectance_1064, 0.4);
  EXPECT_DOUBLE_EQ(*deck.reflectance_1550, 0.35);
  EXPECT_DOUBLE_EQ(*deck.specular, 0.1);
  EXPECT_DOUBLE_EQ(*deck.shininess, 20.0);
  EXPECT_GT(deck.line, 0);
  ASSERT_EQ(scene.boats[0].hot_spots.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.boats[0].hot_spots[0].x_m, -6.0);
  EXPECT_DOUBLE_EQ(scene.boats[0].hot_spots[0].z_m, 2.5);
  EXPECT_DOUBLE_EQ(scene.boats[0].hot_spots[0].radius_m, 1.2);
  EXPECT_DOUBLE_EQ(scene.boats[0].hot_spots[0].temperature_k, 380.0);
  ASSERT_EQ(scene.boats[0].plumes.size(), 1u);
  const emitters::EmitterConfig& funnel = scene.boats[0].plumes[0];
  EXPECT_EQ(funnel.name, "funnel");
  EXPECT_EQ(funnel.position_m, glm::dvec3(-5.0, 0.0, 4.0));
  EXPECT_EQ(funnel.velocity_mps, glm::dvec3(0.0, 0.0, 5.0));
  EXPECT_DOUBLE_EQ(funnel.spread, 0.2);
  EXPECT_DOUBLE_EQ(funnel.rate_hz, 12.0);
  EXPECT_DOUBLE_EQ(funnel.puff.radius_m, 0.4);
  EXPECT_DOUBLE_EQ(funnel.puff.growth_mps, 0.3);
  EXPECT_DOUBLE_EQ(funnel.puff.life_s, 25.0);
  EXPECT_DOUBLE_EQ(funnel.puff.temperature_k, 520.0);
  EXPECT_DOUBLE_EQ(funnel.puff.cooling_s, 5.0);
  EXPECT_DOUBLE_EQ(funnel.puff.emissivity, 0.7);
  EXPECT_DOUBLE_EQ(funnel.puff.emissivity_decay_s, 30.0);
  EXPECT_DOUBLE_EQ(funnel.puff.optical_depth, 1.5);
  EXPECT_DOUBLE_EQ(funnel.puff.albedo[2], 0.22);
  EXPECT_DOUBLE_EQ(funnel.puff.laser_reflectance, 0.03);
  EXPECT_DOUBLE_EQ(funnel.puff.drag_s, 1.2);
  EXPECT_DOUBLE_EQ(funnel.puff.wind_drift, 0.9);
  EXPECT_TRUE(funnel.puff.buoyant);
  EXPECT_TRUE(scene.boats[1].plumes.empty());
  EXPECT_TRUE(scene.wakes.spray.enabled);
  EXPECT_DOUBLE_EQ(scene.wakes.spray.bow_froude, 0.4);
  EXPECT_DOUBLE_EQ(scene.wakes.spray.planing_froude, 2.5);
  EXPECT_DOUBLE_EQ(scene.wakes.spray.impact_mps, 2.0);
  EXPECT_DOUBLE_EQ(scene.wakes.spray.density_per_m2, 0.8);
  EXPECT_DOUBLE_EQ(scene.wakes.spray.puff.life_s, 2.5);
  EXPECT_DOUBLE_EQ(scene.wakes.spray.puff.laser_reflectance, 0.08);
  EXPECT_EQ(scene.wakes.spray.max_particles, 50000u);
  ASSERT_EQ(scene.emitters.size(), 1u);
  const FreeEmitterConfig& flare = scene.emitters[0];
  EXPECT_EQ(flare.emitter.name, "flare");
  EXPECT_DOUBLE_EQ(std::get<LocalPosition>(flare.place).x_m, 200.0);
  EXPECT_DOUBLE_EQ(flare.emitter.position_m.z, 150.0);
  EXPECT_DOUBLE_EQ(flare.emitter.start_s, 1.0);
  EXPECT_DOUBLE_EQ(flare.emitter.duration_s, 20.0);
  EXPECT_DOUBLE_EQ(flare.emitter.velocity_mps.z, -3.0);
  EXPECT_DOUBLE_EQ(flare.emitter.rate_hz, 30.0);
  EXPECT_DOUBLE_EQ(flare.emitter.puff.temperature_k, 1400.0);
  EXPECT_DOUBLE_EQ(flare.emitter.puff.life_s, 2.0);
  EXPECT_TRUE(scene.boats[1].parts.empty());
  EXPECT_EQ(scene.boats[2].hull, HullShape::kObj);
  EXPECT_TRUE(scene.boats[2].obj.is_absolute());
  EXPECT_TRUE(std::holds_alternative<LocalPosition>(scene.boats[2].position));
}

TEST(SceneReaderTest, ReadsTheDemoScenes) {
  const Scene still = read_scene(test::data_dir() / "demo/lanjaron.toml");
  EXPECT_EQ(still.frames.count, 1);
  EXPECT_TRUE(still.sensors.back().ladar.has_value());
  const Scene flight = read_scene(test::data_dir() / "demo/lanjaron_flight.toml");
  EXPECT_EQ(flight.frames.count, 20);
  for (const SensorConfig& sensor : flight.sensors) EXPECT_EQ(sensor.trajectory.size(), 3u);
  const Scene coast = read_scene(test::data_dir() / "demo/kilauea_coast.toml");
  ASSERT_TRUE(coast.ocean.has_value());
  EXPECT_TRUE(coast.terrain.bathymetry.has_value());
}

TEST(SceneReaderTest, ReadsAPackageTerrain) {
  const Scene scene = read_scene(scenes_dir() / "package_terrain.toml");
  ASSERT_TRUE(scene.terrain.package.has_value());
  EXPECT_TRUE(std::filesystem::path(*scene.terrain.package).is_absolute());
  EXPECT_TRUE(scene.terrain.dem.empty());
  EXPECT_EQ(scene.render.terrain, TerrainRenderer::kClipmap);
  EXPECT_EQ(scene.render.clipmap_n, 255);
}

TEST(SceneReaderTest, DefaultsWhereKeysAreAbsent) {
  const Scene scene = read_scene(scenes_dir() / "minimal.toml");
  EXPECT_FALSE(scene.ocean.has_value());  // no [ocean] table: no ocean
  EXPECT_TRUE(scene.wakes.enabled);        // no [wakes] table: wakes for any boat under way
  EXPECT_FALSE(scene.terrain.bathymetry.has_value());
  EXPECT_EQ(scene.terrain.vertical_datum, VerticalDatum::kEllipsoid);
  EXPECT_EQ(scene.terrain.resampling, Resampling::kBilinear);
  EXPECT_FALSE(scene.terrain.resolution_m.has_value());
  EXPECT_TRUE(scene.output.wants(ImageKind::kRange));
  EXPECT_TRUE(scene.output.wants(ImageKind::kVisual));
  EXPECT_DOUBLE_EQ(scene.sensors[0].attitude.pitch_deg, 0.0);
  EXPECT_TRUE(scene.land_cover.splat);
  EXPECT_EQ(scene.land_cover.anisotropy, 8);
  EXPECT_TRUE(scene.land_cover.regions.empty());
  // A [land_cover] table without regions.
  const std::filesystem::path path =
      edited_scene("land_cover_alone", "[[sensor]]", "[land_cover]\nsplat = false\n\n[[sensor]]");
  const Scene hard = read_scene(path);
  std::filesystem::remove(path);
  EXPECT_FALSE(hard.land_cover.splat);
  EXPECT_TRUE(hard.land_cover.regions.empty());
}

TEST(SceneReaderTest, DuplicateSensorNamesAreRefused) {
  std::string text = read_file(scenes_dir() / "minimal.toml");
  text += "\n[[sensor]]\nname = \"camera\"\nposition = { x_m = 0.0, y_m = 0.0, z_m = 10.0 }\n";
  const std::filesystem::path path = scenes_dir() / ".edited-duplicate.toml";
  std::ofstream(path) << text;
  try {
    read_scene(path);
    FAIL();
  } catch (const SceneError& error) {
    EXPECT_EQ(error.key(), "sensor[1].name");
    EXPECT_THAT(error.what(), HasSubstr("a name no other sensor has"));
  }
  std::filesystem::remove(path);
}

TEST(SceneReaderTest, TomlSyntaxErrorNamesLine) {
  const std::filesystem::path path =
      test::write_text_file("scene_reader", "broken.toml", "[scene]\nname = \"x\"\nanchor = {\n");
  try {
    read_scene(path);
    FAIL();
  } catch (const SceneError& error) {
    EXPECT_GE(error.line(), 3);
    EXPECT_THAT(error.what(), HasSubstr("not a valid TOML file"));
  }
}

TEST(SceneReaderTest, MissingSceneFile) {
  EXPECT_THROW(read_scene("/nonexistent/scene.toml"), SceneError);
}

}  // namespace
}  // namespace littoral
