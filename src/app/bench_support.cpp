#include "app/bench_support.hpp"

#include "core/check.hpp"
#include "geo/sensor_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace littoral::app {

double median(std::vector<double> values) {
  LITTORAL_CHECK(!values.empty(), "a median of something");
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

double percentile(std::vector<double> values, double p) {
  LITTORAL_CHECK(!values.empty(), "a percentile of something");
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(p * static_cast<double>(values.size() - 1))];
}

RangeError range_error(const output::FrameImages& reference, const output::FrameImages& test) {
  LITTORAL_CHECK(reference.range_m.size() == test.range_m.size(), "images of one size");
  RangeError e;
  double sum = 0.0;
  std::size_t both = 0, over = 0;
  for (std::size_t k = 0; k < reference.range_m.size(); ++k) {
    if (std::isnan(reference.range_m[k])) continue;
    if (std::isnan(test.range_m[k])) {
      ++e.holes;
      continue;
    }
    const double d = std::abs(double{test.range_m[k]} - reference.range_m[k]);
    sum += d * d;
    e.max_m = std::max(e.max_m, d);
    over += d > 1.0;
    ++both;
  }
  e.rms_m = both ? std::sqrt(sum / static_cast<double>(both)) : 0.0;
  e.over_1m_share = both ? static_cast<double>(over) / static_cast<double>(both) : 0.0;
  return e;
}

FootprintRanges footprint_ranges(const output::FrameImages& supersampled, int k) {
  LITTORAL_CHECK(k >= 1 && supersampled.width % k == 0 && supersampled.height % k == 0,
                 "a supersampled image k times the sensor's size");
  const int width = supersampled.width / k, height = supersampled.height / k;
  FootprintRanges f;
  f.mean_m.assign(static_cast<std::size_t>(width) * height, std::nanf(""));
  f.nearest_m = f.mean_m;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double sum = 0.0, nearest = std::numeric_limits<double>::infinity();
      int hits = 0;
      for (int b = 0; b < k; ++b) {
        for (int a = 0; a < k; ++a) {
          const std::size_t at = static_cast<std::size_t>(y * k + b) * supersampled.width + (x * k + a);
          const float r = supersampled.range_m[at];
          if (std::isnan(r)) continue;
          sum += r;
          nearest = std::min(nearest, double{r});
          ++hits;
        }
      }
      const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
      if (hits == k * k) f.mean_m[pixel] = static_cast<float>(sum / hits);
      if (hits > 0) f.nearest_m[pixel] = static_cast<float>(nearest);
    }
  }
  return f;
}

ErrorPercentiles error_percentiles(const std::vector<float>& reference, const std::vector<float>& test) {
  LITTORAL_CHECK(reference.size() == test.size(), "images of one size");
  std::vector<double> errors;
  for (std::size_t k = 0; k < reference.size(); ++k) {
    if (std::isnan(reference[k]) || std::isnan(test[k])) continue;
    errors.push_back(std::abs(double{test[k]} - reference[k]));
  }
  ErrorPercentiles e;
  e.pixels = errors.size();
  if (errors.empty()) return e;
  e.p50_m = percentile(errors, 0.50);
  e.p95_m = percentile(errors, 0.95);
  e.p99_m = percentile(errors, 0.99);
  e.over_1m_share = static_cast<double>(std::count_if(errors.begin(), errors.end(), [](double d) { return d > 1.0; })) /
                    static_cast<double>(errors.size());
  return e;
}

namespace {

// The DEM's bilinear height at map position (x, y); NaN outside the grid's cell centres or
// where a cell around has no data.
double dem_height(const terrain::DemGrid& dem, double x, double y) {
  const double u = (x - dem.x_min_m) / dem.spacing_m - 0.5, v = (dem.y_max_m - y) / dem.spacing_m - 0.5;
  const int c = static_cast<int>(std::floor(u)), r = static_cast<int>(std::floor(v));
  if (c < 0 || r < 0 || c + 1 >= dem.width || r + 1 >= dem.height) return std::nan("");
  const double fx = u - c, fy = v - r;
  return (1 - fy) * ((1 - fx) * dem.at(c, r) + fx * dem.at(c + 1, r)) +
         fy * ((1 - fx) * dem.at(c, r + 1) + fx * dem.at(c + 1, r + 1));
}

}  // namespace

double height_rms_m(const output::FrameImages& images, const render::SensorView& view,
                    const geo::SceneFrame& frame, const terrain::DemGrid& dem) {
  double sum = 0.0;
  std::size_t count = 0;
  const geo::PixelRays pixel_ray(view.intrinsics, view.pose);
  for (int y = 0; y < images.height; ++y) {
    for (int x = 0; x < images.width; ++x) {
      const float range = images.range_m[static_cast<std::size_t>(y) * images.width + x];
      if (std::isnan(range)) continue;
      const glm::dvec3 ray = pixel_ray(glm::dvec2(x + 0.5, y + 0.5));
      const glm::dvec3 point = view.pose.position_enu + double{range} * ray;
      const LocalPosition map = frame.to_local(frame.enu_to_geodetic(point));
      const double ground = dem_height(dem, map.x_m, map.y_m);
      if (std::isnan(ground)) continue;
      sum += (map.z_m - ground) * (map.z_m - ground);
      ++count;
    }
  }
  return count ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
}

terrain::TerrainMesh clipmap_mesh(const std::vector<clipmap::LevelLayout>& levels, int n,
                                  clipmap::LevelStore& store) {
  terrain::TerrainMesh mesh;
  for (const clipmap::LevelLayout& level : levels) {
    const clipmap::SampleRect window{level.origin.x, level.origin.y, n, n};
    const clipmap::LevelStore::Samples samples = store.read_samples(level.level, window);
    const double s = store.cell_size_m(level.level);
    const auto first = static_cast<std::uint32_t>(mesh.positions_enu.size());
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const clipmap::Texel& t = samples.texels[static_cast<std::size_t>(j) * n + i];
        const double x = static_cast<double>(level.origin.x + i) * s;
        const double y = static_cast<double>(level.origin.y + j) * s;
        // A vertex without data: NaN, which the reference renderer puts at the camera, so its
        // triangles are degenerate, as the clipmap's are (it moves them out of view).
        mesh.positions_enu.push_back(std::isnan(t[3]) ? glm::dvec3(std::nan(""))
                                                      : glm::dvec3(x + t[0], y + t[1], t[2]));
        mesh.normals_enu.emplace_back(0.0f, 0.0f, 1.0f);
        mesh.heights_m.push_back(t[3]);
        mesh.slopes_deg.push_back(0.0f);
      }
    }
    const auto vertex = [&](int i, int j) {
      return first + static_cast<std::uint32_t>(j * n + i);
    };
    for (const clipmap::Region& r : level.regions) {
      for (int j = r.y; j < r.y + r.height; ++j) {
        for (int i = r.x; i < r.x + r.width; ++i) {
          const std::uint32_t a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1),
                              d = vertex(i, j + 1);
          mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
        }
      }
    }
  }
  return mesh;
}

}  // namespace littoral::app
