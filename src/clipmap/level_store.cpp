#include "clipmap/level_store.hpp"

#include "core/check.hpp"

#include <cmath>
#include <limits>

namespace littoral::clipmap {

LevelStore::LevelStore(const package::TerrainPackage& package, const geo::SceneFrame& frame,
                       const ClipmapLayout& layout)
    : package_(&package), frame_(&frame), layout_(layout), reader_(package) {
  LITTORAL_CHECK(layout.level_count() <= package.level_count(),
                 "the clipmap has no more levels than the package");
  const auto& manifest = package.manifest();
  spacing_m_ = manifest.geotransform[1];
  grid_corner_m_ = {manifest.geotransform[0], manifest.geotransform[3]};
  if (manifest.vertical_datum == "egm96") geoid_ = terrain::Egm96Geoid::load();
}

std::vector<Texel> LevelStore::read_samples(int level, const SampleRect& rect) {
  const double s = cell_size_m(level);
  // Package cell columns and rows around the nodes (see the header): one more than nodes.
  const auto x0 = static_cast<std::int64_t>(std::llround(grid_corner_m_[0] / s));
  const auto y0 = static_cast<std::int64_t>(std::llround(grid_corner_m_[1] / s));
  const package::Window window{static_cast<int>(rect.x - x0 - 1),
                               static_cast<int>(y0 - (rect.y + rect.height)), rect.width + 1,
                               rect.height + 1};
  std::vector<float> cells(static_cast<std::size_t>(window.width) * window.height);
  const std::uint64_t before = reader_.bytes_read();
  reader_.read_elevation(level, window, cells);
  counters_.bytes_read += reader_.bytes_read() - before;

  std::vector<Texel> texels(static_cast<std::size_t>(rect.width) * rect.height);
  for (int j = 0; j < rect.height; ++j) {
    for (int i = 0; i < rect.width; ++i) {
      // Node (rect.x + i, rect.y + j) lies between window rows h-1-j, h-j and columns i, i+1.
      const int top = rect.height - 1 - j;
      double sum = 0.0;
      int count = 0;
      for (int dr = 0; dr < 2; ++dr) {
        for (int dc = 0; dc < 2; ++dc) {
          const float v = cells[static_cast<std::size_t>(top + dr) * window.width + i + dc];
          if (!std::isnan(v)) {
            sum += v;
            ++count;
          }
        }
      }
      const double x = static_cast<double>(rect.x + i) * s;
      const double y = static_cast<double>(rect.y + j) * s;
      Texel& texel = texels[static_cast<std::size_t>(j) * rect.width + i];
      if (count == 0) {
        texel = {0.0f, 0.0f, 0.0f, std::numeric_limits<float>::quiet_NaN()};
        continue;
      }
      double h = sum / count;
      if (geoid_) {
        const GeodeticPosition p = frame_->to_geodetic({x, y, 0.0});
        h += geoid_->undulation_m(p.lat_deg, p.lon_deg);
      }
      const glm::dvec3 enu = frame_->local_to_enu({x, y, h});
      texel = {static_cast<float>(enu.x - x), static_cast<float>(enu.y - y),
               static_cast<float>(enu.z), static_cast<float>(h)};
    }
  }
  return texels;
}

Texel LevelStore::texel_at(int level, std::int64_t x, std::int64_t y) {
  return read_samples(level, {x, y, 1, 1}).front();
}

std::vector<TexelUpload> LevelStore::update(double x_m, double y_m, bool toroidal) {
  const std::vector<Int2> next = layout_.origins_around(x_m / spacing_m_, y_m / spacing_m_);
  std::vector<TexelUpload> uploads;
  const int n = layout_.n();
  for (int level = 0; level < layout_.level_count(); ++level) {
    const Int2 to = next[static_cast<std::size_t>(level)];
    std::vector<SampleRect> strips;
    if (!filled_ || (!toroidal && !(to == origins_[static_cast<std::size_t>(level)]))) {
      strips = {{to.x, to.y, n, n}};
      ++counters_.full_refreshes;
    } else {
      strips = exposed_samples(origins_[static_cast<std::size_t>(level)], to, n);
      if (strips.size() == 1 && strips[0].area() == std::int64_t{n} * n) ++counters_.full_refreshes;
    }
    for (const SampleRect& strip : strips) {
      ++counters_.strips_requested;
      const std::vector<Texel> samples = read_samples(level, strip);
      ++counters_.strips_served;
      for (const TexelRect& rect : wrapped_texels(strip, n)) {
        TexelUpload upload{level, rect, {}};
        upload.texels.reserve(static_cast<std::size_t>(rect.width) * rect.height);
        for (int j = 0; j < rect.height; ++j) {
          const auto row = static_cast<std::size_t>(rect.sample_y - strip.y + j);
          const auto column = static_cast<std::size_t>(rect.sample_x - strip.x);
          for (int i = 0; i < rect.width; ++i) {
            upload.texels.push_back(samples[row * static_cast<std::size_t>(strip.width) + column +
                                            static_cast<std::size_t>(i)]);
          }
        }
        counters_.texels_uploaded += upload.texels.size();
        uploads.push_back(std::move(upload));
      }
    }
  }
  origins_ = next;
  filled_ = true;
  return uploads;
}

}  // namespace littoral::clipmap
