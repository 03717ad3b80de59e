#include "clipmap/range_error.hpp"

#include "core/check.hpp"
#include "core/order_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace littoral::clipmap {
namespace {

// Grazing angles under 0.06 degrees are taken as that (a ray along the surface).
constexpr double kMinSinGrazing = 1e-3;

}  // namespace

double LandErrorModel::error_m(int level, bool largest) const {
  const std::vector<double>& errors =
      largest && !height_error_max_m.empty() ? height_error_max_m : height_error_m;
  if (errors.empty()) return 0.0;
  return errors[static_cast<std::size_t>(
      std::clamp(level, 0, static_cast<int>(errors.size()) - 1))];
}

double LandErrorModel::error_m(int level, bool largest, const glm::dvec2& p) const {
  if (!largest || tile_error_max_m.empty() || tile_columns < 1 || tile_rows < 1) {
    return error_m(level, largest);
  }
  const std::vector<double>& here = tile_error_max_m[static_cast<std::size_t>(
      std::clamp(level, 0, static_cast<int>(tile_error_max_m.size()) - 1))];
  LITTORAL_CHECK(
      here.size() == static_cast<std::size_t>(tile_columns) * static_cast<std::size_t>(tile_rows),
      "a level's tile errors, one per tile of the grid");
  // The tile holding p, as prep cut level 0's cells (a cell centre's fraction of the extent).
  const auto part = [](double f, int count) {
    return std::clamp(static_cast<int>(std::floor(f * count)), 0, count - 1);
  };
  const int column = part((p.x - data_min.x) / (data_max.x - data_min.x), tile_columns);
  const int row = part((data_max.y - p.y) / (data_max.y - data_min.y), tile_rows);
  double error = std::numeric_limits<double>::quiet_NaN();
  for (int r = std::max(row - 1, 0); r <= std::min(row + 1, tile_rows - 1); ++r) {
    for (int c = std::max(column - 1, 0); c <= std::min(column + 1, tile_columns - 1); ++c) {
      const double e = here[static_cast<std::size_t>(r) * static_cast<std::size_t>(tile_columns) +
                            static_cast<std::size_t>(c)];
      if (!std::isnan(e)) error = std::isnan(error) ? e : std::max(error, e);
    }
  }
  return std::isnan(error) ? error_m(level, true) : error;
}

int drawing_level(const glm::dvec2& p, const glm::dvec2& c, int first, int last,
                  const LandErrorModel& model) {
  const double d = std::max(std::abs(p.x - c.x), std::abs(p.y - c.y));
  const double half_cells = 0.5 * (model.n - 1) - 1.0;
  int level = first;
  while (level < last && d > half_cells * std::ldexp(model.cell_m, level)) ++level;
  return level;
}

double predicted_range_error_m(std::span<const SightPoint> sight, const glm::dvec2& c, int first,
                               int last, const LandErrorModel& model, bool largest) {
  std::vector<double> errors;
  errors.reserve(sight.size());
  for (const SightPoint& s : sight) {
    if (!model.on_data(s.map_m)) continue;
    const double grazing = std::min(
        std::asin(std::clamp(s.sin_grazing, 0.0, 1.0)) + model.slope_rad, 0.5 * std::numbers::pi);
    errors.push_back(
        model.error_m(drawing_level(s.map_m, c, first, last, model), largest, s.map_m) /
        std::max(std::sin(grazing), kMinSinGrazing));
  }
  if (errors.empty()) return std::numeric_limits<double>::quiet_NaN();
  return nearest_rank(std::span(errors), 0.95);
}

int coarsest_first_within(double budget_m, std::span<const SightPoint> sight, const glm::dvec2& c,
                          int first, int last, const LandErrorModel& model) {
  if (!model.known() || sight.empty()) return first;
  int chosen = first;
  for (int l = first + 1; l <= last; ++l) {
    if (!(predicted_range_error_m(sight, c, l, last, model, true) <= budget_m)) break;
    chosen = l;
  }
  return chosen;
}

}  // namespace littoral::clipmap
