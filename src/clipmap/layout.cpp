#include "clipmap/layout.hpp"

#include "core/check.hpp"

#include <cmath>
#include <cstdlib>

namespace littoral::clipmap {
namespace {

bool is_even(std::int64_t value) { return (value & 1) == 0; }

}  // namespace

ClipmapLayout::ClipmapLayout(int n, int levels, int centred)
    : n_(n), m_((n + 1) / 4), levels_(levels), centred_(centred) {
  LITTORAL_CHECK(n >= 7 && n <= 1023 && ((n + 1) & n) == 0, "n is 2^k - 1 between 7 and 1023");
  LITTORAL_CHECK(levels >= 1 && levels <= 30, "between 1 and 30 levels");
  LITTORAL_CHECK(centred >= 0 && centred < levels, "the centred level within the layout");
}

std::vector<Int2> ClipmapLayout::origins_around(double x, double y) const {
  std::vector<Int2> origins(static_cast<std::size_t>(levels_));
  // The centred level: centred on the viewer (in its own cells: exact, a power of two), origin
  // even.
  const auto half = static_cast<double>(cells_per_side()) / 2.0;
  const double scale = std::ldexp(1.0, -centred_);
  const auto centred_origin = [&](double v, double s) {
    return 2 * static_cast<std::int64_t>(std::floor((v * s - half) / 2.0));
  };
  origins[static_cast<std::size_t>(centred_)] = {centred_origin(x, scale), centred_origin(y, scale)};
  for (int l = centred_ + 1; l < levels_; ++l) {
    // The finer origin in this level's cells; this origin is the even one of c - m, c - m + 1.
    const Int2 finer = origins[static_cast<std::size_t>(l - 1)];
    const Int2 c{finer.x / 2, finer.y / 2};   // exact: finer origins are even
    origins[static_cast<std::size_t>(l)] = {is_even(c.x - m_) ? c.x - m_ : c.x - m_ + 1,
                                            is_even(c.y - m_) ? c.y - m_ : c.y - m_ + 1};
  }
  for (int l = centred_ - 1; l >= 0; --l) {
    // Inside the coarser level O, the finer origin is 2 (O + m - 1) or 2 (O + m) (both nest by
    // the rule above): the one nearer the viewer-centred origin.
    const Int2 coarser = origins[static_cast<std::size_t>(l + 1)];
    const double s = std::ldexp(1.0, -l);
    const auto nearer = [&](std::int64_t o, double v) {
      const std::int64_t ideal = centred_origin(v, s), a = 2 * (o + m_ - 1), b = 2 * (o + m_);
      return std::abs(ideal - a) <= std::abs(ideal - b) ? a : b;
    };
    origins[static_cast<std::size_t>(l)] = {nearer(coarser.x, x), nearer(coarser.y, y)};
  }
  return origins;
}

std::vector<Region> ClipmapLayout::finest_regions() const {
  std::vector<Region> regions;
  const int b = m_ - 1;                               // cells per block side
  const std::array<int, 4> starts = {0, b, 2 * m_, 3 * m_ - 1};
  for (int j : starts) {
    for (int i : starts) regions.push_back({RegionKind::kBlock, i, j, b, b});
  }
  const int side = cells_per_side();
  // The cross: a full-height vertical strip, and the horizontal strip either side of it.
  regions.push_back({RegionKind::kFixup, 2 * m_ - 2, 0, 2, side});
  regions.push_back({RegionKind::kFixup, 0, 2 * m_ - 2, 2 * m_ - 2, 2});
  regions.push_back({RegionKind::kFixup, 2 * m_, 2 * m_ - 2, side - 2 * m_, 2});
  return regions;
}

std::vector<Region> ClipmapLayout::ring_regions(Int2 finer_offset) const {
  std::vector<Region> regions;
  const int b = m_ - 1;
  const std::array<int, 4> starts = {0, b, 2 * m_, 3 * m_ - 1};
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      if ((i == 1 || i == 2) && (j == 1 || j == 2)) continue;   // the central 2 x 2: the hole
      regions.push_back({RegionKind::kBlock, starts[i], starts[j], b, b});
    }
  }
  // Fix-ups: the arms of the cross outside the central region.
  regions.push_back({RegionKind::kFixup, 2 * m_ - 2, 0, 2, b});
  regions.push_back({RegionKind::kFixup, 2 * m_ - 2, 3 * m_ - 1, 2, b});
  regions.push_back({RegionKind::kFixup, 0, 2 * m_ - 2, b, 2});
  regions.push_back({RegionKind::kFixup, 3 * m_ - 1, 2 * m_ - 2, b, 2});
  // The central 2m x 2m region holds the finer level (2m - 1 cells a side) and the L trim.
  const int centre = m_ - 1;
  const auto fx = static_cast<int>(finer_offset.x), fy = static_cast<int>(finer_offset.y);
  LITTORAL_CHECK((fx == m_ - 1 || fx == m_) && (fy == m_ - 1 || fy == m_),
                 "the finer level sits m - 1 or m cells in");
  const int trim_x = fx == m_ - 1 ? 3 * m_ - 2 : centre;     // column left free
  const int trim_y = fy == m_ - 1 ? 3 * m_ - 2 : centre;     // row left free
  regions.push_back({RegionKind::kTrim, trim_x, centre, 1, 2 * m_});
  regions.push_back({RegionKind::kTrim, trim_x == centre ? centre + 1 : centre, trim_y,
                     2 * m_ - 1, 1});
  return regions;
}

std::vector<LevelLayout> ClipmapLayout::levels_around(double x, double y) const {
  return levels_around(x, y, 0);
}

std::vector<LevelLayout> ClipmapLayout::levels_around(double x, double y, int first) const {
  LITTORAL_CHECK(first >= 0 && first < levels_, "first level within the layout");
  const std::vector<Int2> origins = origins_around(x, y);
  std::vector<LevelLayout> levels;
  for (int l = first; l < levels_; ++l) {
    LevelLayout level;
    level.level = l;
    level.origin = origins[static_cast<std::size_t>(l)];
    if (l == first) {
      level.regions = finest_regions();
    } else {
      const Int2 finer = origins[static_cast<std::size_t>(l - 1)];
      level.regions = ring_regions({finer.x / 2 - level.origin.x, finer.y / 2 - level.origin.y});
    }
    levels.push_back(std::move(level));
  }
  return levels;
}

std::vector<Triangle> layout_triangles(const std::vector<LevelLayout>& levels, int n) {
  std::vector<Triangle> triangles;
  for (const LevelLayout& level : levels) {
    const std::int64_t s = level.cell_size();
    const Int2 o = level.origin_finest();
    auto vertex = [&](std::int64_t i, std::int64_t j) { return Int2{o.x + i * s, o.y + j * s}; };
    for (const Region& r : level.regions) {
      for (int j = r.y; j < r.y + r.height; ++j) {
        for (int i = r.x; i < r.x + r.width; ++i) {
          triangles.push_back({{vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)}});
          triangles.push_back({{vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)}});
        }
      }
    }
    if (&level == &levels.back()) continue;
    // Degenerate triangles on this level's outer edge, (even, odd, even) vertex triples, wound
    // against the level's own boundary edges so that the mesh stays consistently oriented.
    const std::int64_t side = n - 1;
    for (std::int64_t k = 0; k + 2 <= side; k += 2) {
      triangles.push_back({{vertex(k + 2, 0), vertex(k + 1, 0), vertex(k, 0)}});
      triangles.push_back({{vertex(k, side), vertex(k + 1, side), vertex(k + 2, side)}});
      triangles.push_back({{vertex(0, k), vertex(0, k + 1), vertex(0, k + 2)}});
      triangles.push_back({{vertex(side, k + 2), vertex(side, k + 1), vertex(side, k)}});
    }
  }
  return triangles;
}

}  // namespace littoral::clipmap
