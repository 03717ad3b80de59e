// `littoral bench clipmap`: error against run time of the clipmap renderer, and its streaming
// under flight, on two packages: the demo's real 25 m Lanjarón DTM and the same DTM refined x8
// with seeded fractal detail (data-prep/fractal_detail.hpp). Views over the package's
// south-centre looking north at three altitudes above the ground (low 150 m at 8 degrees down,
// cruise 1 km at 20, high 5 km at 60, nadir 500 m), 320 x 240 range images over 60 degrees, and
// a 128 x 128, 8 degree ladar 5 km from its footprint (15 degrees down), OpenGL through the
// process's context. Tables (CSV, in --out):
//   clipmap_error.csv   per package, altitude, n and level count: frame time and the range
//                       error against the reference renderer (which meshes the package's full
//                       resolution), height RMS of the seen surface against the DEM, memory;
//                       and the error against each pixel's footprint (4 x 4 rays a pixel on
//                       the full-resolution mesh: their mean, and the nearest as a first return
//                       sees it) as p50 / p95 / p99 and the share over 1 m, for the point-sampled
//                       reference as well as for the clipmap, and for the clipmap drawn with
//                       4 x 4 rays a pixel itself (renderer clipmap_x16, n >= 255), as a ladar's
//                       subsamples see it; `centre` says where the levels were centred
//                       (clipmap/level_focus.hpp): a view whose levels move to its footprint
//                       also has rows with them on the viewer (renderers *_viewer);
//   clipmap_static.csv  per package, altitude, n: a static camera's frame time (median, p99),
//                       the draw with and without culling, and the bare-draw floor (the same
//                       triangles as a static mesh through the reference renderer);
//   clipmap_flight.csv  flights north at 10, 100, 300 m/s with toroidal updates, full refreshes
//                       (n = 255) and streaming: upload bytes per frame against the exposed-strip
//                       minimum, update and frame time (median, p99), detail lowered.
// and clipmap_matrix.png (its gnuplot script clipmap_matrix.gp beside it, run when gnuplot is on
// PATH).

#include "app/bench_support.hpp"
#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "data-prep/fractal_detail.hpp"
#include "geo/sensor_pose.hpp"
#include "gl/context.hpp"
#include "gl/gl_info.hpp"
#include "render/clipmap_renderer.hpp"
#include "render/reference_renderer.hpp"
#include "world/world.hpp"
#include "terrain/dem_reader.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace littoral::app {
namespace {

constexpr GeodeticPosition kAnchor{36.958, -3.459, 0.0};
constexpr int kFootprintRays = 4;  // the footprint reference's rays a pixel, each way
constexpr double kBudgetM = 0.5;   // the range-error budget of the budgeted rows (the scenes' default)

// A view of the bench: its camera `above_ground_m` over the ground at the start looking north
// at `pitch_deg`; the ladar's stands `ahead_m` south of its footprint, `above_ground_m` over the
// footprint's ground (5 km slant range at 15 degrees down), and sees 8 degrees over 128 x 128.
struct Altitude {
  const char* name;
  double above_ground_m;
  double pitch_deg;
  int width_px = 320;
  int height_px = 240;
  double fov_x_deg = 60.0;
  double ahead_m = 0.0;
};
constexpr Altitude kAltitudes[] = {{"low", 150.0, -8.0},
                                   {"cruise", 1000.0, -20.0},
                                   {"high", 5000.0, -60.0},
                                   {"nadir", 500.0, -90.0},
                                   {"ladar", 1294.1, -15.0, 128, 128, 8.0, 4829.6}};

struct BenchPackage {
  std::string name;
  package::TerrainPackage package;
};

std::filesystem::path make_package(const std::filesystem::path& dir, const std::string& dem) {
  if (std::filesystem::exists(dir / "manifest.json")) return dir;
  std::filesystem::remove_all(dir);
  prep::PrepOptions options;
  options.dems = {dem};
  options.anchor = kAnchor;
  options.out = dir;
  prep::Progress quiet(false);
  prep::run_prep(options, quiet);
  return dir;
}

// A table written whole at the end, or not at all.
void write_table(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream file(partial);
    file << text;
    if (!file) throw RuntimeFailure(path.string() + ": cannot write");
  }
  std::filesystem::rename(partial, path);
}

// The bench's sensor at an altitude over the package's south-centre, looking north.
struct Pose {
  double x_m, y_m, z_m;
  const Altitude* altitude;
};

render::SensorView view_at(const geo::SceneFrame& frame, const Pose& p, SensorConfig& sensor, int rays = 1) {
  sensor.width_px = p.altitude->width_px * rays;
  sensor.height_px = p.altitude->height_px * rays;
  sensor.fov_x_deg = p.altitude->fov_x_deg;
  sensor.position = LocalPosition{p.x_m, p.y_m, p.z_m};
  sensor.attitude = {0.0, p.altitude->pitch_deg, 0.0};
  return {geo::intrinsics_of(sensor), geo::make_sensor_pose(frame, sensor), sensor.near_m, sensor.max_range_m};
}

// Enough levels for the coarsest to reach `range_m` from the viewer.
int covering_levels(const clipmap::LevelStore& store, int n, double range_m) {
  int levels = 1;
  while (levels < 14 && 0.5 * (n - 1) * store.cell_size_m(levels - 1) < range_m) ++levels;
  return levels;
}

// The package at full resolution for the reference renderer: whole, or, where that is over the
// reference renderer's node limit (the refined package), a window of whole package cells from
// 1.5 km south of the views' start northwards, as far as the limit allows.
terrain::DemSource reference_dem(const package::TerrainPackage& package, double start_y_m) {
  terrain::DemSource dem = world::package_as_dem(package);
  const auto& extent = package.manifest().document.at("grid").at("extent_local_m");
  const double s = package.manifest().geotransform[1];
  const double x_min = extent.at("x_min").get<double>(), x_max = extent.at("x_max").get<double>();
  const double y_min = extent.at("y_min").get<double>(), y_max = extent.at("y_max").get<double>();
  const double columns = std::ceil((x_max - x_min) / s - 1e-9);
  const double rows = std::floor(static_cast<double>(terrain::kMaxGridNodes) / columns) - 1.0;
  if (rows * s >= y_max - y_min) return dem;
  // Whole cells down from the package's north edge, so the grids coincide.
  const double south = std::max(y_min, start_y_m - 1500.0);
  const double north = y_max - std::ceil((y_max - std::min(y_max, south + rows * s)) / s) * s;
  dem.window = LocalWindow{x_min, north - (rows - 1.0) * s, x_max, north};
  log::info("bench: the reference meshes {:.0f} x {:.0f} cells of the package (its node limit)", columns, rows - 1.0);
  return dem;
}

class ClipmapBench {
 public:
  ClipmapBench(const BenchOptions& options, const geo::SceneFrame& frame)
      : options_(options), frame_(&frame) {
    sensor_.name = "bench";
    sensor_.width_px = 320;
    sensor_.height_px = 240;
    sensor_.fov_x_deg = 60.0;
    sensor_.max_range_m = 30000.0;
    if (options.quick) ns_ = {63, 127};
  }

  void run(const BenchPackage& package) {
    const clipmap::ClipmapLayout probe_layout(63, 1);
    clipmap::LevelStore store(package.package, *frame_, probe_layout);
    const auto& extent = package.package.manifest().document.at("grid").at("extent_local_m");
    const double x = 0.5 * (extent.at("x_min").get<double>() + extent.at("x_max").get<double>());
    const double y = extent.at("y_min").get<double>() +
                     0.25 * (extent.at("y_max").get<double>() - extent.at("y_min").get<double>());
    const auto node = [&](double m) { return static_cast<std::int64_t>(std::llround(store.viewer_cells(m))); };
    const double ground = store.texel_at(0, node(x), node(y))[3];
    if (std::isnan(ground)) throw RuntimeFailure(package.name + ": no terrain under the bench's start");
    log::info("bench {}: reference mesh of the full-resolution DEM", package.name);
    const terrain::DemGrid dem = terrain::read_dem(reference_dem(package.package, y), *frame_);
    const terrain::TerrainMesh mesh = terrain::build_terrain_mesh(dem, *frame_);
    render::ReferenceRenderer reference(mesh, false);
    for (const Altitude& altitude : kAltitudes) {
      if (!wanted(altitude.name)) continue;
      Pose pose{x, y, ground + altitude.above_ground_m, &altitude};
      if (altitude.ahead_m > 0.0) {
        const double seen = store.texel_at(0, node(x), node(y + altitude.ahead_m))[3];
        if (std::isnan(seen)) throw RuntimeFailure(package.name + ": no terrain under the ladar's footprint");
        pose.z_m = seen + altitude.above_ground_m;
      }
      errors(package, pose, reference, mesh.triangle_count(), dem, store);
      for (const int n : sizes(altitude)) {
        const int levels = covering_levels(store, n, sensor_.max_range_m);
        statics(package, pose, n, levels);
        if (altitude.ahead_m > 0.0) continue;  // the flights fly the wide views
        for (const double speed : {10.0, 100.0, 300.0}) {
          if (options_.quick && speed != 100.0) continue;
          for (const char* mode : {"toroidal", "full", "streaming"}) {
            if (std::string(mode) == "full" && n != 255 && !options_.quick) continue;
            flight(package, pose, n, levels, speed, mode, store);
          }
        }
      }
    }
  }

  void finish(const std::filesystem::path& out, const gl::GlInfo& info) const {
    const std::string header = "# renderer: " + info.renderer + "; " + info.version + "\n";
    write_table(out / "clipmap_error.csv", header + kErrorColumns + error_.str());
    write_table(out / "clipmap_static.csv", header + kStaticColumns + static_.str());
    write_table(out / "clipmap_flight.csv", header + kFlightColumns + flight_.str());
  }

 private:
  static constexpr const char* kErrorColumns =
      "package,altitude,renderer,n,levels,first_level,triangles,frame_ms,draw_ms,range_rms_m,"
      "range_max_m,over_1m_share,holes,height_rms_m,gpu_bytes,gpu_bytes_per_level,"
      "fp_mean_p50_m,fp_mean_p95_m,fp_mean_p99_m,fp_mean_over_1m,fp_nearest_p50_m,fp_nearest_p95_m,"
      "fp_nearest_p99_m,fp_nearest_over_1m,footprint_ms,centre,point_p95_m,predicted_p95_m\n";
  static constexpr const char* kStaticColumns =
      "package,altitude,n,levels,frame_median_ms,frame_p99_ms,draw_ms,triangles,draw_unculled_ms,"
      "triangles_unculled,bare_draw_ms,bare_triangles,unculled_over_bare,frame_over_bare\n";
  static constexpr const char* kFlightColumns =
      "package,altitude,speed_m_s,n,levels,mode,frames,upload_bytes_per_frame,"
      "minimum_bytes_per_frame,upload_over_minimum,update_median_ms,update_p99_ms,"
      "frame_median_ms,frame_p99_ms,p99_over_static,triangles_median,lowered_frames,"
      "blocking_fills,latency_mean_ms,cpu_cache_bytes\n";

  void errors(const BenchPackage& package, const Pose& pose, render::ReferenceRenderer& reference,
              std::size_t triangles, const terrain::DemGrid& dem, clipmap::LevelStore& store) {
    const render::SensorView view = view_at(*frame_, pose, sensor_);
    output::FrameImages truth;
    std::vector<double> frame_ms, draw_ms;
    for (int i = 0; i < 4; ++i) {
      truth = reference.render(view, render::Lighting{});
      if (i == 0) continue;
      frame_ms.push_back(reference.last_timings().total_ms());
      draw_ms.push_back(reference.last_timings().draw_ms);
    }
    // The footprint reference: the same view kFootprintRays times finer each way.
    SensorConfig fine = sensor_;
    const render::SensorView fine_view = view_at(*frame_, pose, fine, kFootprintRays);
    const auto fine_start = std::chrono::steady_clock::now();
    const FootprintRanges footprint = footprint_ranges(reference.render(fine_view, render::Lighting{}), kFootprintRays);
    const double footprint_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - fine_start).count();
    const auto footprint_columns = [&](const output::FrameImages& images) {
      const ErrorPercentiles mean = error_percentiles(footprint.mean_m, images.range_m);
      const ErrorPercentiles nearest = error_percentiles(footprint.nearest_m, images.range_m);
      char text[256];
      std::snprintf(text, sizeof text, "%.4f,%.4f,%.4f,%.5f,%.4f,%.4f,%.4f,%.5f", mean.p50_m, mean.p95_m,
                    mean.p99_m, mean.over_1m_share, nearest.p50_m, nearest.p95_m, nearest.p99_m,
                    nearest.over_1m_share);
      return std::string(text);
    };
    char line[768];
    std::snprintf(line, sizeof line, "%s,%s,reference,,,,%zu,%.2f,%.2f,0,0,0,0,%.4f,,,%s,%.1f,,0,\n",
                  package.name.c_str(), pose.altitude->name, triangles, median(frame_ms),
                  median(draw_ms), height_rms_m(truth, view, *frame_, dem), footprint_columns(truth).c_str(),
                  footprint_ms);
    error_ << line;
    // A view whose levels move to its footprint is also measured with them on the viewer.
    render::ClipmapRenderer probe(package.package, *frame_, 63, 1, false);
    probe.render(view, render::Lighting{});
    const bool focused = probe.last_update().on_footprint;
    for (const int n : sizes(*pose.altitude)) {
      const int cover = covering_levels(store, n, sensor_.max_range_m);
      // Fewer levels, all that cover the view, those on the viewer, and all with the scenes'
      // default range-error budget (0.5 m).
      struct Case {
        int levels;
        bool on_footprint;
        double budget_m;
      };
      for (const Case& c : {Case{std::max(1, cover - 2), true, 0.0}, Case{cover, true, 0.0}, Case{cover, false, 0.0},
                            Case{cover, true, kBudgetM}}) {
        const auto [levels, on_footprint, budget_m] = c;
        if (!on_footprint && !focused) continue;
        render::ClipmapRenderer clipmap(package.package, *frame_, n, levels, false);
        clipmap.set_footprint_focus(on_footprint);
        clipmap.set_range_error_budget(budget_m);
        output::FrameImages images;
        frame_ms.clear();
        draw_ms.clear();
        for (int i = 0; i < 5; ++i) {
          images = clipmap.render(view, render::Lighting{});
          if (i == 0) continue;
          frame_ms.push_back(clipmap.last_timings().total_ms());
          draw_ms.push_back(clipmap.last_timings().draw_ms);
        }
        const RangeError e = range_error(truth, images);
        const render::ClipmapRenderer::GpuMemory memory = clipmap.gpu_memory();
        std::snprintf(line, sizeof line, "%s,%s,%s,%d,%d,%d,%zu,%.2f,%.2f,%.4f,%.3f,%.5f,%zu,%.4f,%zu,%zu,%s,,%s,%.4f,%s\n",
                      package.name.c_str(), pose.altitude->name,
                      budget_m > 0.0 ? "clipmap_budget" : on_footprint ? "clipmap" : "clipmap_viewer", n, levels,
                      clipmap.last_timings().first_level, clipmap.last_timings().triangles,
                      median(frame_ms), median(draw_ms), e.rms_m, e.max_m, e.over_1m_share, e.holes,
                      height_rms_m(images, view, *frame_, dem), memory.total(), memory.level_texture_bytes,
                      footprint_columns(images).c_str(), centre(clipmap),
                      error_percentiles(truth.range_m, images.range_m).p95_m, predicted(clipmap).c_str());
        error_ << line;
        log::info("bench {} {} n={} L={}: {:.2f} ms, range RMS {:.3f} m", package.name,
                  pose.altitude->name, n, levels, median(frame_ms), e.rms_m);
      }
      if (n < 255) continue;
      supersampled(package, pose, n, cover, true, fine_view, footprint);
      if (focused) supersampled(package, pose, n, cover, false, fine_view, footprint);
    }
  }

  // The level set's predicted p95 range error (clipmap/range_error.hpp), empty if none.
  static std::string predicted(const render::ClipmapRenderer& clipmap) {
    const double p = clipmap.last_update().range_error_m;
    if (std::isnan(p)) return "";
    char text[32];
    std::snprintf(text, sizeof text, "%.4f", p);
    return text;
  }

  static const char* centre(const render::ClipmapRenderer& clipmap) {
    return clipmap.last_update().on_footprint ? "footprint" : "viewer";
  }

  // The clipmap as a sensor with 4 x 4 subsamples a pixel sees: drawn at the footprint
  // reference's resolution and reduced the same way, against it (mean and nearest).
  void supersampled(const BenchPackage& package, const Pose& pose, int n, int levels, bool on_footprint,
                    const render::SensorView& fine_view, const FootprintRanges& footprint) {
    render::ClipmapRenderer clipmap(package.package, *frame_, n, levels, false);
    clipmap.set_footprint_focus(on_footprint);
    std::vector<double> frame_ms;
    FootprintRanges seen;
    for (int i = 0; i < 4; ++i) {
      const output::FrameImages images = clipmap.render(fine_view, render::Lighting{});
      if (i == 0) continue;
      frame_ms.push_back(clipmap.last_timings().total_ms());
      if (i == 1) seen = footprint_ranges(images, kFootprintRays);
    }
    const ErrorPercentiles mean = error_percentiles(footprint.mean_m, seen.mean_m);
    const ErrorPercentiles nearest = error_percentiles(footprint.nearest_m, seen.nearest_m);
    char line[768];
    std::snprintf(line, sizeof line,
                  "%s,%s,clipmap_x%d%s,%d,%d,%d,%zu,%.2f,,,,,,,,,%.4f,%.4f,%.4f,%.5f,%.4f,%.4f,%.4f,%.5f,,%s,,%s\n",
                  package.name.c_str(), pose.altitude->name, kFootprintRays * kFootprintRays,
                  on_footprint ? "" : "_viewer", n, levels,
                  clipmap.last_timings().first_level, clipmap.last_timings().triangles, median(frame_ms),
                  mean.p50_m, mean.p95_m, mean.p99_m, mean.over_1m_share, nearest.p50_m, nearest.p95_m,
                  nearest.p99_m, nearest.over_1m_share, centre(clipmap), predicted(clipmap).c_str());
    error_ << line;
  }

  void statics(const BenchPackage& package, const Pose& pose, int n, int levels) {
    const render::SensorView view = view_at(*frame_, pose, sensor_);
    render::ClipmapRenderer clipmap(package.package, *frame_, n, levels, false);
    std::vector<double> frame_ms, draw_ms, unculled_ms, bare_ms;
    for (int i = 0; i <= options_.frames; ++i) {
      clipmap.render(view, render::Lighting{});
      if (i == 0) continue;
      frame_ms.push_back(clipmap.last_timings().total_ms());
      draw_ms.push_back(clipmap.last_timings().draw_ms);
    }
    const int first = clipmap.last_timings().first_level;
    const std::size_t triangles = clipmap.last_timings().triangles;
    clipmap.set_culling(false);
    for (int i = 0; i < 6; ++i) {
      clipmap.render(view, render::Lighting{});
      if (i > 0) unculled_ms.push_back(clipmap.last_timings().draw_ms);
    }
    const std::size_t unculled = clipmap.last_timings().triangles;
    // The floor: the same levels' triangles from a static vertex buffer.
    clipmap::ClipmapLayout layout(n, levels);
    clipmap::LevelStore store(package.package, *frame_, layout);
    const glm::dvec2 centre = clipmap.last_update().centre_map;
    const terrain::TerrainMesh mesh = clipmap_mesh(
        layout.levels_around(store.viewer_cells(centre.x), store.viewer_cells(centre.y), first), n, store);
    render::ReferenceRenderer bare(mesh, false);
    for (int i = 0; i < 6; ++i) {
      bare.render(view, render::Lighting{});
      if (i > 0) bare_ms.push_back(bare.last_timings().draw_ms);
    }
    char line[512];
    std::snprintf(line, sizeof line, "%s,%s,%d,%d,%.2f,%.2f,%.2f,%zu,%.2f,%zu,%.2f,%zu,%.3f,%.3f\n",
                  package.name.c_str(), pose.altitude->name, n, levels, median(frame_ms),
                  percentile(frame_ms, 0.99), median(draw_ms), triangles, median(unculled_ms),
                  unculled, median(bare_ms), mesh.triangle_count(), median(unculled_ms) / median(bare_ms),
                  median(frame_ms) / median(bare_ms));
    static_ << line;
    static_p99_ms_ = percentile(frame_ms, 0.99);
  }

  void flight(const BenchPackage& package, Pose pose, int n, int levels, double speed,
              const std::string& mode, const clipmap::LevelStore& store) {
    render::ClipmapRenderer clipmap(package.package, *frame_, n, levels, false, mode != "full");
    if (mode == "streaming") clipmap.enable_streaming(clipmap::StreamOptions{});
    const clipmap::ClipmapLayout layout(n, levels);
    const std::size_t texel_bytes = clipmap::land_vertex_bytes(package.package.manifest().has_classes);
    clipmap.render(view_at(*frame_, pose, sensor_), render::Lighting{});   // the first fill
    // Streaming: the flight starts complete (the budget may take several frames to fill).
    for (int k = 0; clipmap.streamer() && k < 4 * levels; ++k) {
      clipmap.streamer()->wait_idle(std::chrono::seconds(60));
      clipmap.render(view_at(*frame_, pose, sensor_), render::Lighting{});
      if (!clipmap.last_timings().detail_lowered) break;
    }
    const auto targets = [&](const Pose& p) {
      return layout.origins_around(store.viewer_cells(p.x_m), store.viewer_cells(p.y_m));
    };
    std::vector<clipmap::Int2> before = targets(pose);
    std::vector<double> update_ms, frame_ms, triangles;
    double uploaded = 0.0, minimum = 0.0;
    int lowered = 0;
    for (int k = 1; k <= options_.frames; ++k) {
      pose.y_m += speed / 30.0;
      clipmap.render(view_at(*frame_, pose, sensor_), render::Lighting{});
      const render::ClipmapTimings& t = clipmap.last_timings();
      const std::vector<clipmap::Int2> after = targets(pose);
      for (int l = t.first_level; l < levels; ++l) {
        const auto index = static_cast<std::size_t>(l);
        for (const clipmap::SampleRect& s : clipmap::exposed_samples(before[index], after[index], n)) {
          minimum += static_cast<double>(s.area()) * static_cast<double>(texel_bytes);
        }
      }
      before = after;
      uploaded += static_cast<double>(t.upload_bytes);
      update_ms.push_back(t.update_ms);
      frame_ms.push_back(t.total_ms());
      triangles.push_back(static_cast<double>(t.triangles));
      lowered += t.detail_lowered;
    }
    const clipmap::StreamCounters c = clipmap.streamer() ? clipmap.streamer()->counters() : clipmap::StreamCounters{};
    const double frames = options_.frames;
    // No level moved (a slow flight over coarse cells): no ratio.
    char ratio[32] = "";
    if (minimum > 0.0) std::snprintf(ratio, sizeof ratio, "%.3f", uploaded / minimum);
    char line[640];
    std::snprintf(line, sizeof line,
                  "%s,%s,%.0f,%d,%d,%s,%d,%.0f,%.0f,%s,%.3f,%.3f,%.2f,%.2f,%.3f,%.0f,%d,%llu,%.2f,%zu\n",
                  package.name.c_str(), pose.altitude->name, speed, n, levels, mode.c_str(),
                  options_.frames, uploaded / frames, minimum / frames, ratio, median(update_ms),
                  percentile(update_ms, 0.99), median(frame_ms), percentile(frame_ms, 0.99),
                  percentile(frame_ms, 0.99) / static_p99_ms_, median(triangles), lowered,
                  static_cast<unsigned long long>(c.blocking_fills),
                  c.latency_ms_mean(), clipmap.streamer() ? clipmap.streamer()->cache_bytes() : 0);
    flight_ << line;
  }

  // The ladar's footprint runs 2.5 km along its look: n = 1023 holds it in the finest level.
  std::vector<int> sizes(const Altitude& altitude) const {
    std::vector<int> ns = ns_;
    if (altitude.ahead_m > 0.0 && !options_.quick) ns.push_back(1023);
    return ns;
  }

  bool wanted(const std::string& view) const {
    if (options_.quick) return view == "cruise";
    return std::find(options_.views.begin(), options_.views.end(), view) != options_.views.end();
  }

  BenchOptions options_;
  const geo::SceneFrame* frame_;
  SensorConfig sensor_;
  std::vector<int> ns_ = {63, 127, 255, 511};
  std::ostringstream error_, static_, flight_;
  double static_p99_ms_ = 0.0;  // statics() of the (package, altitude, n) the flights fly
};

// clipmap_matrix.png: range RMS against frame time (one point per configuration; the reference's
// frame times on the axis floor) and the n = 255 flights' p99 frame time over the static
// camera's, by mode and speed. The gnuplot script is written beside the tables (clipmap_matrix.gp)
// and run when gnuplot is on PATH.
void plot(const std::filesystem::path& out) {
  const std::string dir = out.string();
  std::ostringstream script;
  script << "set terminal pngcairo size 1100,480 noenhanced\n"
         << "set output '" << dir << "/clipmap_matrix.png'\n"
         << "set datafile separator ','\nset multiplot layout 1,2\n"
         << "set title 'range RMS against the reference renderer (320 x 240)'\nset logscale xy\n"
         << "set xlabel 'frame time (ms, median)'\nset ylabel 'range RMS (m)'\nset key bottom left\n"
         << "set yrange [1e-4:1000]\n"
         << "plot for [p in 'demo large'] for [a in 'low cruise high nadir ladar'] '" << dir
         << "/clipmap_error.csv' using (strcol(1) eq p && strcol(2) eq a && strcol(3) eq 'clipmap'"
         << " ? $8 : NaN):($10 > 1e-4 ? $10 : 1e-4) with points title p.' '.a, \\\n"
         << "  '" << dir << "/clipmap_error.csv' using (strcol(3) eq 'reference' ? $8 : NaN):(1e-4)"
         << " with points pt 5 ps 1.5 lc 'black' title 'reference frame times'\n"
         << "set title 'flights, n = 255: p99 frame time over the static camera'\n"
         << "set xlabel 'speed (m/s)'\nset ylabel 'p99 frame / static p99'\nset key top left\n"
         << "set yrange [0.5:50]\nset xrange [5:500]\n"
         << "plot for [m in 'toroidal streaming full'] '" << dir << "/clipmap_flight.csv' "
         << "using (strcol(6) eq m && $4 == 255 ? $3 : NaN):15 with points title m\n"
         << "unset multiplot\n";
  write_table(out / "clipmap_matrix.gp", script.str());
  const std::string command = "gnuplot '" + (out / "clipmap_matrix.gp").string() + "' 2>/dev/null";
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    log::warn("bench clipmap: no gnuplot: CSV tables and the plot's script only");
  } else if (std::system(command.c_str()) != 0) {
    log::warn("bench clipmap: gnuplot failed on {}: no clipmap_matrix.png", dir);
  }
}

}  // namespace

void bench_clipmap_command(const BenchOptions& options, std::ostream& out) {
  if (!std::filesystem::exists(options.dem)) {
    throw InputError(options.dem.string() + ": no such DEM (the bench reads the Lanjarón DTM)");
  }
  std::filesystem::create_directories(options.out / "packages");
  std::vector<BenchPackage> packages;
  packages.push_back({"demo", package::TerrainPackage::open(
                                  make_package(options.out / "packages/demo", options.dem.string()).string())});
  if (!options.quick) {
    const std::filesystem::path refined = options.out / "packages" /
                                          ("lanjaron_x" + std::to_string(options.factor) + ".tif");
    if (!std::filesystem::exists(refined)) {
      log::info("bench clipmap: refining the DTM x{} (seed {})", options.factor, options.seed);
      prep::write_refined_dem(options.dem, refined, prep::DetailOptions{options.factor, options.seed, 0.8});
    }
    packages.push_back({"large", package::TerrainPackage::open(
                                     make_package(options.out / "packages/large", refined.string()).string())});
  }
  if (options.packages_only) {
    for (const BenchPackage& package : packages) out << package.package.location() << '\n';
    return;
  }
  const auto context = gl::create_headless_context();
  const gl::GlInfo info = gl::query_gl_info();
  const geo::SceneFrame frame(kAnchor);
  ClipmapBench bench(options, frame);
  for (const BenchPackage& package : packages) {
    bench.run(package);
    bench.finish(options.out, info);   // each package's rows kept as soon as they are measured
  }
  plot(options.out);
  for (const char* name : {"clipmap_error.csv", "clipmap_static.csv", "clipmap_flight.csv", "clipmap_matrix.png"}) {
    if (std::filesystem::exists(options.out / name)) out << (options.out / name).string() << '\n';
  }
}

}  // namespace littoral::app
