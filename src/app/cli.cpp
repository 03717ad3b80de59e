#include "app/cli.hpp"

#include "app/commands.hpp"
#include "scene/scene.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/parallel.hpp"
#include "core/version.hpp"
#include "package/file_check.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string_view>

namespace littoral::app {
namespace {

const std::map<std::string, Platform> kPlatforms{{"auto", Platform::kAuto},
                                                 {"device", Platform::kDevice},
                                                 {"surfaceless", Platform::kSurfaceless},
                                                 {"window", Platform::kWindow}};

void add_platform_option(CLI::App& command, Platform& platform) {
  command
      .add_option("--platform", platform,
                  "OpenGL platform: auto (EGL device, else Mesa surfaceless), device, "
                  "surfaceless, or window (GLFW)")
      ->transform(CLI::CheckedTransformer(kPlatforms, CLI::ignore_case));
}

void add_prep_options(CLI::App& prep, PrepRequest& request) {
  prep::PrepOptions& o = request.options;
  prep.add_option("--dem", o.dems, "elevation raster (repeat to mosaic; later ones win)")
      ->required();
  prep.add_option("--bathymetry", o.bathymetry, "coarse topo-bathymetry grid under the DEMs");
  prep.add_option("--lcc", o.lcc, "land-cover class raster");
  prep.add_option("--legend", o.legend,
                  "legend of --lcc: corine, worldcover, nlcd, globcover2009, igbp, glc2000, umd, "
                  "or a CSV file");
  prep.add_option("--water-mask", o.water_mask,
                  "raster: 0 land, other values water, 255 not covered (other sources decide)");
  prep.add_option("--anchor", request.anchor, "scene anchor LAT,LON in degrees");
  prep.add_option("--scene", request.scene, "take the anchor from this scene file");
  prep.add_option("--src-srs", o.src_srs, "CRS of inputs that carry none (e.g. EPSG:4326)");
  prep.add_option("--licence", o.licence, "licence note recorded for the sources");
  prep.add_option("--resolution", o.resolution_m,
                  "cell size in metres (default: the finest DEM's native resolution)")
      ->check(CLI::Range(0.01, 100000.0));
  const std::map<std::string, Resampling> elevation{{"bilinear", Resampling::kBilinear},
                                                    {"cubic", Resampling::kCubic}};
  prep.add_option("--resampling", o.elevation_resampling, "elevation: bilinear or cubic")
      ->transform(CLI::CheckedTransformer(elevation, CLI::ignore_case));
  const std::map<std::string, prep::ClassResampling> classes{
      {"nearest", prep::ClassResampling::kNearest}, {"mode", prep::ClassResampling::kMode}};
  prep.add_option("--class-resampling", o.class_resampling, "land cover: nearest or mode")
      ->transform(CLI::CheckedTransformer(classes, CLI::ignore_case));
  prep.add_option("--vertical-datum", o.vertical_datum,
                  "what the DEM heights are above: egm96 (default) or ellipsoid");
  prep.add_option("--max-cells", o.max_cells, "refuse packages of more cells (default 4e8)")
      ->check(CLI::PositiveNumber);
  prep.add_option("--fill-max-px", o.fill_max_px,
                  "fill no-data holes up to this many pixels (default 64)")
      ->check(CLI::NonNegativeNumber);
  prep.add_option("--coast-blend-px", o.coast_blend_px,
                  "width of the bathymetry blend at the coast, pixels (default 8)")
      ->check(CLI::PositiveNumber);
  prep.add_option("--shelf-slope", o.shelf_slope,
                  "a DEM whose sea is 0 m, without --bathymetry: the sea floor falls at this slope "
                  "from the coast (e.g. 0.02) where the land cover says water");
  prep.add_option("--shelf-depth", o.shelf_depth_m,
                  "the shelf's greatest depth, metres (default 200)");
  prep.add_option("--out", o.out, "package directory to create (must not exist)")->required();
  prep.add_flag("-q,--quiet", request.quiet, "no progress bar");
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"littoral: near-shore and open-sea scenes for ladar and infrared sensor testing"};
  app.set_version_flag("--version", std::string("littoral ") + kVersion + " (" + kGitDescribe + ")");
  app.require_subcommand(1);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical or off");
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "log warnings and errors only");
  unsigned threads = 0;
  app.add_option("--threads", threads,
                 "threads for the CPU stages (ladar signal model, infrared, point clouds, DEM warps); "
                 "default: every hardware thread. The results are the same for any number")
      ->envname("LITTORAL_THREADS")
      ->check(CLI::Range(1u, 256u));
  package::PackageCheck package_check = package::PackageCheck::kFull;
  const std::map<std::string, package::PackageCheck> checks{{"full", package::PackageCheck::kFull},
                                                            {"size", package::PackageCheck::kSize},
                                                            {"none", package::PackageCheck::kNone}};
  app.add_option("--package-check", package_check,
                 "terrain package files against their manifest when opened: full (sizes, and "
                 "SHA-256 of local files; default), size, or none")
      ->envname("LITTORAL_PACKAGE_CHECK")
      ->transform(CLI::CheckedTransformer(checks, CLI::ignore_case));

  Platform platform = Platform::kAuto;
  CLI::App* info = app.add_subcommand("info", "print the OpenGL context and its limits");
  add_platform_option(*info, platform);

  std::filesystem::path scene_file;
  CLI::App* plan = app.add_subcommand("plan", "print what a scene builds and reads");
  plan->add_option("scene", scene_file, "scene file (TOML)")->required();
  bool plan_json = false;
  plan->add_flag("--json", plan_json, "write the plan as JSON");

  RenderRequest render_request;
  CLI::App* render = app.add_subcommand("render", "render a scene's sensors to images");
  render->add_option("scene", render_request.scene_file, "scene file (TOML)")->required();
  render->add_option("--out", render_request.out_dir, "output directory (created if missing)");
  render->add_option("--frames", render_request.frames,
                     "frames A:B (A to B - 1), A:, :B or A; default: all the scene's frames");
  render->add_option("--shard", render_request.shard,
                     "i/N: render block i (from 0) of N of the selected frames");
  render->add_option("--timings", render_request.timings,
                     "write each frame's stage times (ms) and triangles to this CSV file");
  render->add_flag("--no-write{false}", render_request.write,
                   "render every frame but write no frame files (with --timings: the render's own cost)");
  render->add_flag("--resume", render_request.resume,
                   "skip the frames whose files are all in --out and complete (checked against their sidecars)");
  add_platform_option(*render, platform);

  PointsRequest points_request;
  std::string point_formats = "las";
  CLI::App* points = app.add_subcommand("points", "point clouds (LAS, PLY) of ladar frames rendered earlier");
  points->add_option("frames", points_request.frames, "frames: each one's .exr or .json")->required();
  points->add_option("--out", points_request.out_dir, "output directory (created if missing)")->required();
  points->add_option("--crs", points_request.crs, "utm, ecef, enu, local or EPSG:<code>; default: the scene's");
  points->add_option("--format", point_formats, "las, ply or las,ply (default las)")
      ->check(CLI::IsMember({"las", "ply", "las,ply", "ply,las"}));

  FlyRequest fly_request;
  PolarRequest polar_request;
  CLI::App* polar = app.add_subcommand("polar", "a boat's radiant intensity by direction: CSV and polar plots");
  polar->add_option("scene", polar_request.scene_file, "scene file (TOML)")->required();
  polar->add_option("--boat", polar_request.boat, "the boat's name")->required();
  polar->add_option("--band", polar_request.band, "lwir (default), mwir or visual");
  polar->add_option("--elevations", polar_request.elevations_deg, "elevations in degrees (default 0 15 30 60)")
      ->delimiter(',');
  polar->add_option("--azimuths", polar_request.azimuths, "directions around the boat (default 24)")
      ->check(CLI::Range(1, 3600));
  polar->add_option("--distance", polar_request.distance_m, "metres from the boat (default 50 lengths)")
      ->check(CLI::PositiveNumber);
  polar->add_option("--size", polar_request.size_px, "image side in pixels (default 256)")->check(CLI::Range(16, 4096));
  polar->add_option("--time", polar_request.time_s, "scene time, s (default: the scene's start)");
  polar->add_option("--out", polar_request.out_dir, "output directory (created if missing)")->required();
  add_platform_option(*polar, platform);

  CLI::App* fly = app.add_subcommand("fly", "fly a scene's sensor in a window (GLFW)");
  fly->add_option("scene", fly_request.scene_file, "scene file (TOML)")->required();
  fly->add_option("--sensor", fly_request.sensor, "which sensor flies (default: the first)");
  fly->add_option("--script", fly_request.script, "scripted input instead of the keyboard");
  fly->add_option("--screenshots", fly_request.screenshots, "directory for screenshots (P)");
  fly->add_option("--timings", fly_request.timings,
                  "write each frame's times, level, resident memory and streaming counters to this CSV file");

  PrepRequest prep_request;
  CLI::App* prep = app.add_subcommand("prep", "build a terrain package from DEM and land-cover rasters");
  add_prep_options(*prep, prep_request);

  BenchOptions bench_options;
  CLI::App* bench = app.add_subcommand("bench", "benchmarks (CSV and a PNG plot)");
  bench->require_subcommand(1);
  CLI::App* bench_clipmap = bench->add_subcommand(
      "clipmap", "clipmap error against run time, and streaming in flight, on the demo DTM and a "
                 "refined large package");
  bench_clipmap->add_option("--out", bench_options.out, "output directory (default out/bench)");
  bench_clipmap->add_option("--dem", bench_options.dem, "the DTM (default the bundled Lanjaron DTM)");
  bench_clipmap->add_option("--factor", bench_options.factor, "large package: refinement factor")
      ->check(CLI::IsMember({1, 2, 4, 8, 16}));
  bench_clipmap->add_option("--seed", bench_options.seed, "large package: fractal detail seed");
  bench_clipmap->add_option("--frames", bench_options.frames,
                            "frames per flight and static camera (default 60)")
      ->check(CLI::Range(2, 10000));
  bench_clipmap->add_option("--views", bench_options.views,
                            "views to measure: low, cruise, high, nadir, ladar (default all)")
      ->delimiter(',')
      ->check(CLI::IsMember({"low", "cruise", "high", "nadir", "ladar"}));
  bench_clipmap->add_flag("--packages-only", bench_options.packages_only,
                          "prepare the demo and large packages (kept under --out) and print their paths; "
                          "no measurement (the soak, scripts/soak.sh, flies over the large one)");
  bench_clipmap->add_flag("--quick", bench_options.quick,
                          "demo package, cruise altitude, n 63 and 127, 100 m/s only");

  WaterBenchOptions water_bench;
  CLI::App* bench_water = bench->add_subcommand(
      "water", "the coastal frame's draw against the bare draw of its triangles, and its updates");
  bench_water->add_option("scene", water_bench.scene, "scene file (its first sensor is measured)")->required();
  bench_water->add_option("--out", water_bench.out, "output directory (default out/bench): water_floor.csv");
  bench_water->add_option("--repeats", water_bench.repeats, "static-camera frames and floor draws (default 7)")
      ->check(CLI::Range(1, 1000));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const char* env_threads = std::getenv("LITTORAL_THREADS");
    const bool threads_argument = std::any_of(argv + 1, argv + argc, [](const char* arg) {
      return std::string_view(arg).starts_with("--threads");
    });
    if (env_threads && !threads_argument && std::string_view(error.what()).starts_with("--threads")) {
      err << "error: the environment's LITTORAL_THREADS=" << env_threads
          << " is not a thread count from 1 to 256 (--threads)\n";
      return kExitBadInput;
    }
    const int code = app.exit(error, out, err);
    return code == 0 ? kExitSuccess : kExitBadInput;
  }

  try {
    log::set_level(quiet ? "warn" : log_level);
    set_parallel_threads(threads);
    package::set_package_check(package_check);
    if (info->parsed()) info_command(platform, out);
    if (plan->parsed()) plan_command(scene_file, plan_json, out);
    if (render->parsed()) {
      render_request.platform = platform;
      render_request.quiet = quiet;
      render_command(render_request, out);
    }
    if (points->parsed()) {
      points_request.las = point_formats.find("las") != std::string::npos;
      points_request.ply = point_formats.find("ply") != std::string::npos;
      points_command(points_request, out);
    }
    if (polar->parsed()) {
      polar_request.platform = platform;
      polar_request.quiet = quiet;
      polar_command(polar_request, out);
    }
    if (fly->parsed()) {
      fly_request.quiet = quiet;
      fly_command(fly_request, out);
    }
    if (bench_clipmap->parsed()) bench_clipmap_command(bench_options, out);
    if (bench_water->parsed()) bench_water_command(water_bench, out);
    if (prep->parsed()) {
      prep_request.quiet = prep_request.quiet || quiet;
      prep_command(prep_request, out);
    }
    return kExitSuccess;
  } catch (const InputError& error) {
    err << "error: " << error.what() << '\n';
    return kExitBadInput;
  } catch (const Interrupted& error) {
    err << "stopped: " << error.what() << '\n';
    return 128 + error.signal();
  } catch (const std::exception& error) {
    err << "failure: " << error.what() << '\n';
    return kExitFailure;
  }
}

}  // namespace littoral::app
