// What a ladar frame's point clouds add to its output time (docs/outputs.md): a 256 x 256
// flash-ladar frame with subsamples (first, strongest and last returns; a third of the
// detectors with three distinct returns) seen from 3 km over the Lanjaron anchor. Median
// milliseconds of 7 runs each of: the frame's EXR, ladar PNGs and sidecar (output::write_frame),
// its points in each CRS, the LAS and PLY bytes, the LAS written, and the frame's files with the
// LAS as a render writes them (the points on a second thread) in turn with the files alone, 31
// pairs (the median ratio and its quartiles in comments). CSV on stdout:
//   case,crs,points,median_ms
//   bench_points [OUT_DIR]   (scripts/bench-points.sh)

#include "core/counter_rng.hpp"
#include "geo/sensor_pose.hpp"
#include "output/frame_writer.hpp"
#include "points/frame_points.hpp"
#include "points/gps_time.hpp"
#include "points/ladar_points.hpp"
#include "points/point_files.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>

namespace {

using namespace littoral;

double median_ms(const std::function<void()>& work, int runs = 7) {
  std::vector<double> ms;
  for (int k = 0; k < runs; ++k) {
    const auto start = std::chrono::steady_clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

constexpr int kPairs = 31;

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5)];
}

output::FrameImages three_return_frame(int size) {
  output::FrameImages f;
  f.width = f.height = size;
  const std::size_t n = f.pixel_count();
  ladar::LadarImages& l = f.ladar;
  l.subsamples = 2;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (auto* v : {&l.range_m, &l.intensity, &l.passive, &l.valid, &l.returns, &l.first_m, &l.strongest_m, &l.last_m}) {
    v->assign(n, 0.0f);
  }
  for (ladar::EchoImages* e : {&l.chosen, &l.first, &l.strongest, &l.last}) {
    for (auto* v : {&e->ideal_range_m, &e->intensity, &e->number, &e->material, &e->incidence_deg}) v->assign(n, nan);
  }
  f.range_m.assign(n, 0.0f);
  for (std::size_t p = 0; p < n; ++p) {
    const float base = 3400.0f + 0.01f * static_cast<float>(p % 977);
    const bool three = p % 3 == 0;
    l.valid[p] = 1.0f;
    l.returns[p] = three ? 3.0f : 1.0f;
    l.first_m[p] = base;
    l.strongest_m[p] = three ? base + 4.0f : base;
    l.last_m[p] = three ? base + 9.0f : base;
    l.range_m[p] = f.range_m[p] = l.first_m[p];
    l.intensity[p] = 1e-7f * static_cast<float>(1 + p % 13);
    l.passive[p] = 1e-9f;
    const auto fill = [&](ladar::EchoImages& e, float range, float number) {
      e.ideal_range_m[p] = range;
      e.intensity[p] = l.intensity[p];
      e.number[p] = number;
      e.material[p] = static_cast<float>(1 + p % 21);
      e.incidence_deg[p] = 12.0f;
    };
    fill(l.chosen, l.first_m[p], 1.0f);
    fill(l.first, l.first_m[p], 1.0f);
    fill(l.strongest, l.strongest_m[p], three ? 2.0f : 1.0f);
    fill(l.last, l.last_m[p], three ? 3.0f : 1.0f);
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out =
      (argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::temp_directory_path() / "littoral_bench_points") /
      "frames";
  std::filesystem::remove_all(out);  // the last run's frames
  std::filesystem::create_directories(out);
  int next_frame = 0;  // each run writes new files, as a render does (not over the last run's)
  const geo::SceneFrame frame({36.958, -3.459, 0.0});
  const geo::PinholeIntrinsics intrinsics{256, 256, 30.0};
  const geo::SensorPose pose = geo::make_sensor_pose(frame, {36.95, -3.465, 3000.0}, {30.0, -60.0, 0.0});
  const output::FrameImages images = three_return_frame(256);
  output::OutputConfig config;
  config.images = {output::ImageKind::kRange};
  const nlohmann::json sidecar = {{"frame", 0}};
  // The frame's images and sidecar, as `littoral render` writes them without point clouds.
  const auto write_frame_files = [&](output::AtomicFileSet& files, int k) {
    const auto written = output::write_frame(files, out, "ladar", k, images, config);
    output::write_sidecar(files, out, "ladar", k, sidecar, written);
  };
  std::cout << "# 256 x 256 ladar frame, subsamples 2, a third of the detectors with 3 returns\n";
  std::cout << "case,crs,points,median_ms\n";
  const double frame_ms = median_ms([&] {
    output::AtomicFileSet files;
    write_frame_files(files, next_frame++);
    files.commit();
  });
  std::cout << "frame_files,-,0," << frame_ms << '\n';
  for (const char* name : {"utm", "ecef", "enu", "local", "EPSG:25830", "EPSG:4326"}) {
    points::PointsConfig pc;
    pc.las = true;
    pc.crs = *points::parse_crs(name);
    const points::FramePointWriter writer(pc, frame, points::BoatOfMaterial(256, -1));
    std::vector<points::LadarPoint> cloud;
    const double points_ms = median_ms([&] { cloud = writer.points(images.ladar, intrinsics, pose, 0.0); });
    std::cout << "points," << name << ',' << cloud.size() << ',' << points_ms << '\n';
    if (std::string(name) != "utm" && std::string(name) != "ecef") continue;
    points::PointFileInfo info;
    info.crs_wkt = writer.crs().wkt();
    std::vector<std::uint8_t> bytes;
    std::cout << "las_bytes," << name << "," << cloud.size() << ',' << median_ms([&] { bytes = points::las_bytes(cloud, info); }) << '\n';
    std::cout << "ply_bytes," << name << "," << cloud.size() << ',' << median_ms([&] { bytes = points::ply_bytes(cloud, info); }) << '\n';
    const double write_ms = median_ms([&] {
      output::AtomicFileSet files;
      writer.write(files, out, "ladar", next_frame++, 0.0, writer.points(images.ladar, intrinsics, pose, 0.0));
      files.commit();
    });
    std::cout << "points_las_written," << name << "," << cloud.size() << ',' << write_ms << '\n';
    std::cout << "# " << name << ": LAS (points + file) / frame files = " << write_ms / frame_ms << '\n';
    // As `littoral render` writes them: the frame's files with the points made and written on a
    // second thread meanwhile, against the files alone, in pairs whose order alternates (the VM's
    // speed drifts and its neighbours come and go): the medians of each and of the pairs' ratios,
    // with the ratios' quartiles.
    std::vector<double> alone, together, ratio;
    for (int pair = 0; pair < kPairs; ++pair) {
      const auto files_alone = [&] {
        return median_ms([&] {
          output::AtomicFileSet files;
          write_frame_files(files, next_frame++);
          files.commit();
        }, 1);
      };
      const auto files_and_points = [&] {
        return median_ms([&] {
          output::AtomicFileSet files;
          points::write_sensor_frame(files, out, "ladar", next_frame++, {images, sidecar, intrinsics, pose, 0.0}, config, &writer);
          files.commit();
        }, 1);
      };
      if (pair % 2 == 0) {
        alone.push_back(files_alone());
        together.push_back(files_and_points());
      } else {
        together.push_back(files_and_points());
        alone.push_back(files_alone());
      }
      ratio.push_back(together.back() / alone.back());
    }
    std::cout << "frame_files_in_turn," << name << ",0," << quantile(alone, 0.5) << '\n';
    std::cout << "frame_files_and_las_in_turn," << name << ',' << cloud.size() << ',' << quantile(together, 0.5) << '\n';
    std::cout << "# " << name << ": frame files with LAS / without, " << kPairs << " pairs: median ratio "
              << quantile(ratio, 0.5) << " (quartiles " << quantile(ratio, 0.25) << " - " << quantile(ratio, 0.75) << ")\n";
  }
  return 0;
}
