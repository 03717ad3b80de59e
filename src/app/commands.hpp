#pragma once
// The subcommands. Each returns normally on success and throws InputError / RuntimeFailure,
// which cli.cpp turns into a message and an exit code.

#include "data-prep/prep.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace littoral::app {

enum class Platform { kAuto, kDevice, kSurfaceless, kWindow };

// `littoral info`: the GL context (vendor, renderer, version, limits) and library versions.
void info_command(Platform platform, std::ostream& out);

// `littoral plan SCENE [--json]`: what the scene builds and why (and what it leaves out), the
// data it reads, each sensor's passes and files (scene/plan.hpp); as JSON with --json.
void plan_command(const std::filesystem::path& scene_file, bool json, std::ostream& out);

struct RenderRequest {
  std::filesystem::path scene_file;
  std::filesystem::path out_dir;
  Platform platform = Platform::kAuto;
  bool quiet = false;
  std::optional<std::string> frames;  // --frames A:B (core/frame_selection.hpp)
  std::optional<std::string> shard;   // --shard i/N
  std::optional<std::filesystem::path> timings;  // --timings FILE: per-frame costs, CSV
  bool write = true;  // --no-write: render every frame and write no frame files (timing runs)
  bool resume = false;  // --resume: skip the frames whose files are all in place and complete
};

// `littoral render SCENE --out DIR`: renders every sensor of the scene into DIR, frame by frame
// (preparing the terrain package first when the scene names a DEM and renders through the
// clipmap); prints each file written.
void render_command(const RenderRequest& request, std::ostream& out);

struct PointsRequest {
  std::vector<std::filesystem::path> frames;  // each frame's .exr or .json
  std::filesystem::path out_dir;
  std::optional<std::string> crs;  // --crs; default: the scene's output.points_crs
  bool las = true;                 // --format las,ply
  bool ply = false;
};

// `littoral points FRAME... --out DIR [--crs CRS] [--format las,ply]`: the point clouds of ladar
// frames rendered earlier (docs/outputs.md), byte for byte those a render with output.points
// writes; every frame is read and checked before any file is written, and all are written or none.
void points_command(const PointsRequest& request, std::ostream& out);

struct PolarRequest {
  std::filesystem::path scene_file;
  std::string boat;
  std::string band = "lwir";            // lwir, mwir or visual
  std::vector<double> elevations_deg;   // empty: 0, 15, 30, 60
  int azimuths = 24;
  std::optional<double> distance_m;     // default: 50 boat lengths
  int size_px = 256;
  std::optional<double> time_s;         // default: the scene's start
  std::filesystem::path out_dir;
  Platform platform = Platform::kAuto;
  bool quiet = false;
};

// `littoral polar SCENE --boat NAME --band lwir|mwir|visual [--elevations ...] --out DIR`: the
// boat's radiant intensity by direction (app/polar.hpp) as CSV, a gnuplot script and, where
// gnuplot is installed, a 2D polar plot per elevation and a 3D surface (PNG).
void polar_command(const PolarRequest& request, std::ostream& out);

struct FlyRequest {
  std::filesystem::path scene_file;
  std::string sensor;                              // default: the scene's first
  std::optional<std::filesystem::path> script;     // scripted input (app/fly_script.hpp)
  std::optional<std::filesystem::path> screenshots;  // where P writes; default: here
  std::optional<std::filesystem::path> timings;  // a CSV row a frame (app/fly_log.hpp)
  bool quiet = false;
};

// `littoral fly SCENE`: a GLFW window flying the scene's sensor (app/flight_controls.hpp for
// the keys), switching sensor modes live; prints screenshot paths, the last pose, and the
// frame times and streaming counters of the flight. SIGINT or SIGTERM ends it as Esc does.
void fly_command(const FlyRequest& request, std::ostream& out);

struct PrepRequest {
  prep::PrepOptions options;   // all but the anchor
  std::string anchor;          // "LAT,LON", or
  std::filesystem::path scene; // a scene file whose anchor to use
  bool quiet = false;          // no progress bar
};

// `littoral prep --dem A ... --out PACKAGE`: builds a terrain package (data-prep/prep.hpp).
void prep_command(PrepRequest request, std::ostream& out);

struct BenchOptions {
  std::filesystem::path out = "out/bench";
  std::filesystem::path dem = "data/lanjaron/cnig_mdt_lanjaron_25m.tif";  // the real DTM
  int factor = 8;             // the large package: the DTM refined by this, with fractal detail
  std::uint64_t seed = 7;     // ... seeded with this
  int frames = 60;            // per flight and static run (2 s at 30 Hz)
  bool quick = false;         // the demo package, cruise altitude, n 63 and 127, 100 m/s only
  bool packages_only = false; // prepare the packages (under out/packages), print their paths, stop
  std::vector<std::string> views = {"low", "cruise", "high", "nadir", "ladar"};
};

// `littoral bench clipmap`: the clipmap's error against run time and its streaming in flight
// (app/bench_clipmap.cpp for the tables); prints the files written.
void bench_clipmap_command(const BenchOptions& options, std::ostream& out);

struct WaterBenchOptions {
  std::filesystem::path scene;  // a scene whose first sensor sees sea on the level set
  std::filesystem::path out = "out/bench";
  int repeats = 7;              // static-camera frames and floor draws
};

// `littoral bench water`: the coastal frame's draw against the bare draw of its own triangles
// from a static buffer, and its first-frame and per-frame update (app/bench_water.cpp).
void bench_water_command(const WaterBenchOptions& options, std::ostream& out);

}  // namespace littoral::app
