#include "clipmap/level_store.hpp"

#include "core/check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace littoral::clipmap {
namespace {

// The bilinear value at continuous cell coordinates (u, v) (cell centres at integers) of a
// window of cells, over the valid ones of the four around the point; NaN where none is.
double bilinear(const std::vector<float>& cells, const package::Window& window, double u, double v) {
  const double u_floor = std::floor(u), v_floor = std::floor(v);
  const int column = static_cast<int>(u_floor) - window.x, row = static_cast<int>(v_floor) - window.y;
  const double fx = u - u_floor, fy = v - v_floor;
  double sum = 0.0, weight = 0.0;
  for (int dr = 0; dr < 2; ++dr) {
    for (int dc = 0; dc < 2; ++dc) {
      const auto at = static_cast<std::size_t>(row + dr) * static_cast<std::size_t>(window.width) +
                      static_cast<std::size_t>(column + dc);
      const float value = cells[at];
      const double w = (dc ? fx : 1.0 - fx) * (dr ? fy : 1.0 - fy);
      if (w == 0.0 || std::isnan(value)) continue;
      sum += w * value;
      weight += w;
    }
  }
  return weight > 0.0 ? sum / weight : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

LevelStore::LevelStore(const package::TerrainPackage& package, const geo::SceneFrame& frame,
                       const ClipmapLayout& layout, StoreLayer layer, int level_offset)
    : package_(&package), frame_(&frame), layout_(layout), layer_(layer),
      level_offset_(level_offset), reader_(package),
      origins_(static_cast<std::size_t>(layout.level_count())),
      bounds_(static_cast<std::size_t>(layout.level_count())),
      current_(static_cast<std::size_t>(layout.level_count()), false) {
  LITTORAL_CHECK(level_offset <= 0, "store levels start at or below the package's level 0");
  const auto& manifest = package.manifest();
  spacing_m_ = manifest.geotransform[1];
  grid_corner_m_ = {manifest.geotransform[0], manifest.geotransform[3]};
  if (manifest.vertical_datum == "egm96") geoid_ = terrain::Egm96Geoid::shared();
}

double LevelStore::sea_level_m(double x_m, double y_m) const {
  if (!geoid_) return 0.0;
  const GeodeticPosition p = frame_->to_geodetic(LocalPosition{x_m, y_m, 0.0});
  return geoid_->undulation_m(p.lat_deg, p.lon_deg);
}

bool LevelStore::is_sea(float height, std::uint8_t water) const {
  // Heights here are above the sea level. Terrain under it is flooded whatever the mask says
  // (prep's coast blend lowers land cells next to bathymetry below the sea level).
  if (height < -kSeaTolerance_m) return true;
  if (water == package::kWaterNoData) return sea_beyond_data_ && std::isnan(height);
  return water == 1 && !(height > kSeaTolerance_m);
}

Texel LevelStore::texel_of(double x, double y, const CellSample& cells,
                           const geo::LatticeGeodesy& geodesy, glm::dmat3* jacobian) const {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  if (layer_ == StoreLayer::kTerrain && std::isnan(cells.height)) return {0.0f, 0.0f, 0.0f, kNaN};
  const double sea = geoid_ ? geoid_->undulation_m(geodesy.lat_deg, geodesy.lon_deg) : 0.0;
  if (layer_ == StoreLayer::kTerrain) {
    const double h = cells.height + sea;  // heights above the geoid become ellipsoidal
    const glm::dvec3 enu = geodesy.enu + h * geodesy.up;
    if (jacobian) *jacobian = glm::dmat3(geodesy.d_dx, geodesy.d_dy, geodesy.up);
    return {static_cast<float>(enu.x - x), static_cast<float>(enu.y - y), static_cast<float>(enu.z),
            static_cast<float>(h)};
  }
  const glm::dvec3 enu = geodesy.enu + sea * geodesy.up;
  float depth = kNaN;
  if (is_sea(cells.nearest_height, cells.nearest_code)) {
    depth = std::isnan(cells.nearest_height) || std::isnan(cells.height)
                ? kDeepWater_m
                : static_cast<float>(-cells.height);
  } else if (cells.touches_sea) {
    depth = std::isnan(cells.height) ? 0.0f : static_cast<float>(-cells.height);
  }
  return {static_cast<float>(enu.x - x), static_cast<float>(enu.y - y), static_cast<float>(enu.z),
          depth};
}

LevelStore::Samples LevelStore::read_samples(int level, const SampleRect& rect) {
  const double s = cell_size_m(level), half_cell = lattice_offset_m();
  // Levels coarser than the package's coarsest read that one (at a stride of 2^excess nodes);
  // levels finer than its level 0 interpolate level 0.
  const int source_level = std::clamp(level + level_offset_, 0, package_->level_count() - 1);
  const double source_s = spacing_m_ * std::ldexp(1.0, source_level);
  // Continuous cell coordinates of a vertex in the source level (cell centres are integers).
  auto u_of = [&](std::int64_t x) {
    return (static_cast<double>(x) * s + half_cell - grid_corner_m_[0]) / source_s - 0.5;
  };
  auto v_of = [&](std::int64_t y) {
    return (grid_corner_m_[1] - (static_cast<double>(y) * s + half_cell)) / source_s - 0.5;
  };
  const auto u_first = static_cast<int>(std::floor(u_of(rect.x)));
  const auto v_first = static_cast<int>(std::floor(v_of(rect.y + rect.height - 1)));
  const auto u_last = static_cast<int>(std::floor(u_of(rect.x + rect.width - 1))) + 1;
  const auto v_last = static_cast<int>(std::floor(v_of(rect.y))) + 1;
  // One cell of margin: the water layer looks at the 3 x 3 cells around each vertex's nearest.
  const int margin = layer_ == StoreLayer::kWater ? 1 : 0;
  const package::Window window{u_first - margin, v_first - margin,
                               u_last - u_first + 1 + 2 * margin, v_last - v_first + 1 + 2 * margin};
  std::vector<float> cells(static_cast<std::size_t>(window.width) * window.height);
  const std::uint64_t before = reader_.bytes_read();
  reader_.read_elevation(source_level, window, cells);
  // The nearest-cell layer: classes for the terrain, the water mask for the water layer.
  const bool with_codes = has_classes() || layer_ == StoreLayer::kWater;
  std::vector<std::uint8_t> codes(with_codes ? cells.size() : 0, lcc::kNoMaterial);
  if (with_codes) {
    if (layer_ == StoreLayer::kWater) {
      reader_.read_water(source_level, window, codes);
    } else {
      reader_.read_classes(source_level, window, codes);
    }
  }
  counters_.bytes_read += reader_.bytes_read() - before;

  Samples samples;
  if (has_classes()) samples.classes.resize(static_cast<std::size_t>(rect.width) * rect.height);
  samples.texels.resize(static_cast<std::size_t>(rect.width) * rect.height);
  std::vector<glm::dmat3> jacobians(has_normals() ? samples.texels.size() : 0);
  const geo::FrameLattice lattice(*frame_, s, half_cell, geo::FrameLattice::stride_for(s), has_normals());
  geo::FrameLattice::Rectangle geodesy = lattice.rectangle(rect.x, rect.y, rect.width, rect.height);
  for (int j = 0; j < rect.height; ++j) {
    const double v = v_of(rect.y + j);
    const std::vector<geo::LatticeGeodesy>& row_geodesy = geodesy.row(j);
    const int nearest_row = static_cast<int>(std::floor(v + 0.5)) - window.y;
    for (int i = 0; i < rect.width; ++i) {
      const double u = u_of(rect.x + i);
      CellSample sample;
      sample.height = bilinear(cells, window, u, v);
      // Nearest cell: the one whose centre (an integer coordinate) is closest.
      const int nearest_column = static_cast<int>(std::floor(u + 0.5)) - window.x;
      const auto nearest = static_cast<std::size_t>(nearest_row) * window.width +
                           static_cast<std::size_t>(nearest_column);
      sample.nearest_height = cells[nearest];
      if (layer_ == StoreLayer::kWater) {
        for (int dr = -1; dr <= 1 && !sample.touches_sea; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const auto at = static_cast<std::size_t>(nearest_row + dr) * window.width +
                            static_cast<std::size_t>(nearest_column + dc);
            if (is_sea(cells[at], codes[at])) sample.touches_sea = true;
          }
        }
      }
      sample.nearest_code = codes.empty() ? lcc::kNoMaterial : codes[nearest];
      const std::size_t out = static_cast<std::size_t>(j) * rect.width + i;
      if (has_classes()) samples.classes[out] = sample.nearest_code;
      const double x = static_cast<double>(rect.x + i) * s, y = static_cast<double>(rect.y + j) * s;
      samples.texels[out] = texel_of(x, y, sample, row_geodesy[static_cast<std::size_t>(i)], has_normals() ? &jacobians[out] : nullptr);
    }
  }
  if (has_normals()) samples.normals = read_normals(level, rect, samples.texels, jacobians);
  return samples;
}

std::vector<NormalQuad> LevelStore::read_normals(int level, const SampleRect& rect,
                                                 const std::vector<Texel>& texels,
                                                 const std::vector<glm::dmat3>& jacobians) {
  const double half_step = 0.5 * cell_size_m(level), half_cell = lattice_offset_m();
  const int source_level = std::clamp(level - 1 + level_offset_, 0, package_->level_count() - 1);
  const double source_s = spacing_m_ * std::ldexp(1.0, source_level);
  // The differences span a source cell at least: on the finest level (no finer data) a vertex's
  // texel is then the central difference of its neighbours and a midpoint's the mean of the two
  // vertices' (the reference renderer's interpolated vertex normals), not one cell's facet.
  const int stride = half_step < source_s ? 2 : 1;
  const double step = stride * half_step;
  // The half-step lattice around the rectangle: point k (k = 2 X + a, a in -stride ... 1 +
  // stride) at k half_step, so that a point's value never depends on which rectangle it was read
  // for.
  const std::int64_t kx0 = 2 * rect.x - stride, ky0 = 2 * rect.y - stride;
  const int columns = 2 * rect.width + 2 * stride, rows = 2 * rect.height + 2 * stride;
  auto u_of = [&](std::int64_t k) {
    return (static_cast<double>(k) * half_step + half_cell - grid_corner_m_[0]) / source_s - 0.5;
  };
  auto v_of = [&](std::int64_t k) {
    return (grid_corner_m_[1] - (static_cast<double>(k) * half_step + half_cell)) / source_s - 0.5;
  };
  const auto u_first = static_cast<int>(std::floor(u_of(kx0)));
  const auto u_last = static_cast<int>(std::floor(u_of(kx0 + columns - 1))) + 1;
  const auto v_first = static_cast<int>(std::floor(v_of(ky0 + rows - 1)));
  const auto v_last = static_cast<int>(std::floor(v_of(ky0))) + 1;
  const package::Window window{u_first, v_first, u_last - u_first + 1, v_last - v_first + 1};
  std::vector<float> cells(static_cast<std::size_t>(window.width) * window.height);
  const std::uint64_t before = reader_.bytes_read();
  reader_.read_elevation(source_level, window, cells);
  counters_.bytes_read += reader_.bytes_read() - before;
  std::vector<double> heights(static_cast<std::size_t>(columns) * rows);
  for (int b = 0; b < rows; ++b) {
    for (int a = 0; a < columns; ++a) {
      heights[static_cast<std::size_t>(b) * columns + a] = bilinear(cells, window, u_of(kx0 + a), v_of(ky0 + b));
    }
  }
  const auto height = [&](int a, int b) { return heights[static_cast<std::size_t>(b) * columns + a]; };
  std::vector<NormalQuad> quads(texels.size());
  for (int j = 0; j < rect.height; ++j) {
    for (int i = 0; i < rect.width; ++i) {
      const std::size_t at = static_cast<std::size_t>(j) * rect.width + i;
      for (int k = 0; k < 4; ++k) {
        const int a = 2 * i + k % 2 + stride, b = 2 * j + k / 2 + stride;  // the texel's point
        glm::dvec3 normal{0.0, 0.0, 1.0};  // a vertex without data: never drawn
        if (!std::isnan(texels[at][3])) {
          const double h_x = gradient(height(a - stride, b), height(a, b), height(a + stride, b), step);
          const double h_y = gradient(height(a, b - stride), height(a, b), height(a, b + stride), step);
          normal = surface_normal(jacobians[at], h_x, h_y);
        }
        quads[at][static_cast<std::size_t>(k)] = encode_normal(normal);
      }
    }
  }
  return quads;
}

void DeltaBounds::add(const Texel& t) {
  if (std::isnan(t[3])) return;
  for (std::size_t k = 0; k < 3; ++k) {
    lo[k] = any ? std::min(lo[k], t[k]) : t[k];
    hi[k] = any ? std::max(hi[k], t[k]) : t[k];
  }
  any = true;
}

Texel LevelStore::texel_at(int level, std::int64_t x, std::int64_t y) {
  return read_samples(level, {x, y, 1, 1}).texels.front();
}

NormalQuad LevelStore::normals_at(int level, std::int64_t x, std::int64_t y) {
  LITTORAL_CHECK(has_normals(), "the water layer has no normal map");
  return read_samples(level, {x, y, 1, 1}).normals.front();
}

std::uint8_t LevelStore::class_at(int level, std::int64_t x, std::int64_t y) {
  if (!has_classes()) return lcc::kNoMaterial;
  return read_samples(level, {x, y, 1, 1}).classes.front();
}

std::vector<TexelUpload> LevelStore::update(double x_m, double y_m, bool toroidal, int first) {
  const std::vector<Int2> next = layout_.origins_around(viewer_cells(x_m), viewer_cells(y_m));
  std::vector<TexelUpload> uploads;
  const int n = layout_.n();
  for (int level = 0; level < layout_.level_count(); ++level) {
    const auto index = static_cast<std::size_t>(level);
    const Int2 to = next[index];
    if (level < first) {
      current_[index] = false;
      continue;
    }
    std::vector<SampleRect> strips;
    if (!current_[index] || (!toroidal && !(to == origins_[index]))) {
      strips = {{to.x, to.y, n, n}};
      ++counters_.full_refreshes;
    } else {
      strips = exposed_samples(origins_[static_cast<std::size_t>(level)], to, n);
      if (strips.size() == 1 && strips[0].area() == std::int64_t{n} * n) ++counters_.full_refreshes;
    }
    for (const SampleRect& strip : strips) {
      ++counters_.strips_requested;
      const Samples samples = read_samples(level, strip);
      ++counters_.strips_served;
      for (const Texel& t : samples.texels) bounds_[static_cast<std::size_t>(level)].add(t);
      for (const TexelRect& rect : wrapped_texels(strip, n)) {
        TexelUpload upload{level, rect, {}, {}, {}};
        const std::size_t count = static_cast<std::size_t>(rect.width) * rect.height;
        upload.texels.reserve(count);
        if (!samples.classes.empty()) upload.classes.reserve(count);
        if (!samples.normals.empty()) upload.normals.reserve(count);
        for (int j = 0; j < rect.height; ++j) {
          const auto row = static_cast<std::size_t>(rect.sample_y - strip.y + j);
          const auto column = static_cast<std::size_t>(rect.sample_x - strip.x);
          const std::size_t start = row * static_cast<std::size_t>(strip.width) + column;
          for (int i = 0; i < rect.width; ++i) {
            upload.texels.push_back(samples.texels[start + static_cast<std::size_t>(i)]);
            if (!samples.classes.empty()) {
              upload.classes.push_back(samples.classes[start + static_cast<std::size_t>(i)]);
            }
            if (!samples.normals.empty()) {
              upload.normals.push_back(samples.normals[start + static_cast<std::size_t>(i)]);
            }
          }
        }
        counters_.texels_uploaded += upload.texels.size();
        uploads.push_back(std::move(upload));
      }
    }
  }
  for (int level = first; level < layout_.level_count(); ++level) {
    origins_[static_cast<std::size_t>(level)] = next[static_cast<std::size_t>(level)];
    current_[static_cast<std::size_t>(level)] = true;
  }
  return uploads;
}

}  // namespace littoral::clipmap
