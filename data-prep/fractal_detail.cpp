#include "data-prep/fractal_detail.hpp"

#include "core/check.hpp"
#include "core/counter_rng.hpp"
#include "core/error.hpp"
#include "terrain/detail/gdal_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace littoral::prep {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr std::uint64_t kDetailStream = 0x6672616374616cULL;  // "fractal"

// Catmull-Rom weights for a fraction t in [0, 1) over the samples at -1, 0, 1, 2.
std::array<double, 4> catmull_rom(double t) {
  const double t2 = t * t, t3 = t2 * t;
  return {0.5 * (-t3 + 2 * t2 - t), 0.5 * (3 * t3 - 5 * t2 + 2), 0.5 * (-3 * t3 + 4 * t2 + t),
          0.5 * (t3 - t2)};
}

// The source at continuous cell coordinates (u, v) (cell centres are integers): bicubic where
// the 4 x 4 cells around are valid, else bilinear over the valid ones of the 2 x 2; edges clamp.
float interpolate(const FloatGrid& g, double u, double v) {
  const int x0 = static_cast<int>(std::floor(u)), y0 = static_cast<int>(std::floor(v));
  const double fx = u - x0, fy = v - y0;
  const auto cell = [&](int x, int y) {
    return g.at(std::clamp(x, 0, g.width - 1), std::clamp(y, 0, g.height - 1));
  };
  const std::array<double, 4> wx = catmull_rom(fx), wy = catmull_rom(fy);
  double sum = 0.0;
  bool complete = true;
  for (int j = 0; j < 4 && complete; ++j) {
    for (int i = 0; i < 4; ++i) {
      const float h = cell(x0 - 1 + i, y0 - 1 + j);
      if (std::isnan(h)) {
        complete = false;
        break;
      }
      sum += wx[static_cast<std::size_t>(i)] * wy[static_cast<std::size_t>(j)] * h;
    }
  }
  if (complete) return static_cast<float>(sum);
  double weighted = 0.0, weight = 0.0;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      const float h = cell(x0 + i, y0 + j);
      const double w = (i ? fx : 1 - fx) * (j ? fy : 1 - fy);
      if (std::isnan(h) || w == 0.0) continue;
      weighted += w * h;
      weight += w;
    }
  }
  return weight > 0.0 ? static_cast<float>(weighted / weight) : kNaN;
}

// Value noise of one octave at refined cell (x, y): normal lattice values every `spacing`
// refined cells, interpolated with a smoothstep between the four nodes around.
double value_noise(std::uint64_t seed, int octave, int spacing, int x, int y) {
  const double u = (x + 0.5) / spacing, v = (y + 0.5) / spacing;
  const auto i0 = static_cast<std::int64_t>(std::floor(u)), j0 = static_cast<std::int64_t>(std::floor(v));
  const auto smooth = [](double t) { return t * t * (3 - 2 * t); };
  const double sx = smooth(u - static_cast<double>(i0)), sy = smooth(v - static_cast<double>(j0));
  const auto node = [&](std::int64_t i, std::int64_t j) {
    const RandomKey key{seed, kDetailStream, static_cast<std::uint64_t>(octave),
                        static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j)};
    return random_normal_pair(key).first;
  };
  const double bottom = (1 - sx) * node(i0, j0) + sx * node(i0 + 1, j0);
  const double top = (1 - sx) * node(i0, j0 + 1) + sx * node(i0 + 1, j0 + 1);
  return (1 - sy) * bottom + sy * top;
}

}  // namespace

double grid_roughness(const FloatGrid& g) {
  double sum = 0.0;
  std::size_t count = 0;
  for (int y = 1; y + 1 < g.height; ++y) {
    for (int x = 1; x + 1 < g.width; ++x) {
      const float c = g.at(x, y), w = g.at(x - 1, y), e = g.at(x + 1, y), n = g.at(x, y - 1),
                  s = g.at(x, y + 1);
      if (std::isnan(c) || std::isnan(w) || std::isnan(e) || std::isnan(n) || std::isnan(s)) continue;
      const double r = c - 0.25 * (double{w} + e + n + s);
      sum += r * r;
      ++count;
    }
  }
  return count ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
}

FloatGrid refine_with_detail(const FloatGrid& source, const DetailOptions& options) {
  const int f = options.factor;
  LITTORAL_CHECK(f >= 1 && f <= 64 && (f & (f - 1)) == 0, "a refinement factor 2^k up to 64");
  LITTORAL_CHECK(source.width > 0 && source.height > 0, "a non-empty source grid");
  const double sigma = grid_roughness(source);
  int octaves = 0;
  while ((1 << octaves) < f) ++octaves;
  FloatGrid out{source.width * f, source.height * f, {}};
  out.values.resize(static_cast<std::size_t>(out.width) * out.height);
  for (int y = 0; y < out.height; ++y) {
    const double v = (y + 0.5) / f - 0.5;
    for (int x = 0; x < out.width; ++x) {
      const double u = (x + 0.5) / f - 0.5;
      const float nearest = source.at(std::clamp(static_cast<int>(std::lround(u)), 0, source.width - 1),
                                      std::clamp(static_cast<int>(std::lround(v)), 0, source.height - 1));
      float h = std::isnan(nearest) ? kNaN : interpolate(source, u, v);
      if (!std::isnan(h) && sigma > 0.0) {
        double detail = 0.0;
        for (int k = 1; k <= octaves; ++k) {
          detail += sigma * std::pow(2.0, -k * options.hurst) * value_noise(options.seed, k, f >> k, x, y);
        }
        h = static_cast<float>(h + detail);
      }
      out.values[static_cast<std::size_t>(y) * out.width + x] = h;
    }
  }
  return out;
}

void write_refined_dem(const std::filesystem::path& in, const std::filesystem::path& out,
                       const DetailOptions& options) {
  using terrain::detail::DatasetPtr;
  terrain::detail::ensure_gdal_registered();
  const DatasetPtr source = terrain::detail::open_raster(in.string());
  GDALRasterBand* band = source->GetRasterBand(1);
  FloatGrid grid{source->GetRasterXSize(), source->GetRasterYSize(), {}};
  grid.values.resize(static_cast<std::size_t>(grid.width) * grid.height);
  terrain::detail::GdalErrorCapture errors;
  if (band->RasterIO(GF_Read, 0, 0, grid.width, grid.height, grid.values.data(), grid.width,
                     grid.height, GDT_Float32, 0, 0) != CE_None) {
    throw DataError(in, "cannot read band 1: " + errors.text());
  }
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  if (has_nodata) {
    for (float& h : grid.values) {
      if (h == static_cast<float>(nodata)) h = kNaN;
    }
  }
  FloatGrid refined = refine_with_detail(grid, options);
  const float fill = has_nodata ? static_cast<float>(nodata) : -9999.0f;
  for (float& h : refined.values) {
    if (std::isnan(h)) h = fill;
  }
  std::array<double, 6> gt{};
  if (source->GetGeoTransform(gt.data()) != CE_None) throw DataError(in, "no geotransform");
  gt[1] /= options.factor;
  gt[2] /= options.factor;
  gt[4] /= options.factor;
  gt[5] /= options.factor;
  const std::filesystem::path partial = out.string() + ".partial";
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  const char* create_options[] = {"TILED=YES", "COMPRESS=DEFLATE", "PREDICTOR=3", "BIGTIFF=IF_SAFER",
                                  nullptr};
  {
    DatasetPtr dataset(driver->Create(partial.string().c_str(), refined.width, refined.height, 1,
                                      GDT_Float32, const_cast<char**>(create_options)));
    if (!dataset) throw DataError(out, "cannot create: " + errors.text());
    dataset->SetGeoTransform(gt.data());
    dataset->SetSpatialRef(source->GetSpatialRef());
    GDALRasterBand* target = dataset->GetRasterBand(1);
    target->SetNoDataValue(fill);
    if (target->RasterIO(GF_Write, 0, 0, refined.width, refined.height, refined.values.data(),
                         refined.width, refined.height, GDT_Float32, 0, 0) != CE_None) {
      dataset.reset();
      std::filesystem::remove(partial);
      throw DataError(out, "cannot write: " + errors.text());
    }
  }
  std::filesystem::rename(partial, out);
}

}  // namespace littoral::prep
