#pragma once
// Discs of the wakes (wave particles, foam patches): their kernel, a uniform grid over them (each
// disc listed in every cell it touches, so a point reads the discs of its own cell only; cells of
// the discs' median radius, at most about four million of them) and their budget. Plain C++,
// header only.

#include "core/check.hpp"
#include "core/order_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <span>
#include <vector>

namespace littoral::wake {

// The discs' kernel W(s) = (1 + cos(pi s)) / 2 for s < 1, and its integral over the unit disc.
inline double kernel(double s) { return 0.5 * (1.0 + std::cos(std::numbers::pi * s)); }
inline constexpr double kKernelArea = std::numbers::pi / 2.0 - 2.0 / std::numbers::pi;

// Keeps at most `budget` of `items`, the rest in their order: the weakest go first (`weaker(a,
// b)`: a goes before b; ties by position). Returns how many went.
template <typename T, typename Weaker>
std::size_t drop_weakest(std::vector<T>& items, std::size_t budget, Weaker weaker) {
  if (items.size() <= budget) return 0;
  const std::size_t drop = items.size() - budget;
  std::vector<std::uint32_t> order(items.size());
  std::iota(order.begin(), order.end(), 0u);
  std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(drop), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) {
                     if (weaker(items[a], items[b])) return true;
                     if (weaker(items[b], items[a])) return false;
                     return a < b;
                   });
  std::vector<char> keep(items.size(), 1);
  for (std::size_t j = 0; j < drop; ++j) keep[order[j]] = 0;
  std::size_t out = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (keep[i]) items[out++] = items[i];
  }
  items.resize(out);
  return drop;
}

// Where discs lie (x0, y0, x1, y1; empty when x0 > x1).
struct WakeBounds {
  double x0 = 1.0, y0 = 1.0, x1 = 0.0, y1 = 0.0;
  bool empty() const { return x0 > x1; }
};

// The union of two bounds.
inline WakeBounds merged(const WakeBounds& a, const WakeBounds& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

class DiscIndex {
 public:
  // Discs: anything with x, y and radius members (m).
  template <typename Disc>
  void build(std::span<const Disc> discs) {
    cell_start_.clear();
    cell_items_.clear();
    nx_ = ny_ = 0;
    bounds_ = {};
    if (discs.empty()) return;
    double x_lo = discs[0].x, x_hi = x_lo, y_lo = discs[0].y, y_hi = y_lo;
    std::vector<double> radii;
    radii.reserve(discs.size());
    for (const Disc& d : discs) {
      x_lo = std::min(x_lo, d.x - d.radius), x_hi = std::max(x_hi, d.x + d.radius);
      y_lo = std::min(y_lo, d.y - d.radius), y_hi = std::max(y_hi, d.y + d.radius);
      radii.push_back(d.radius);
    }
    cell_ = std::max(
        {1.0, upper_median(std::span(radii)), std::sqrt((x_hi - x_lo) * (y_hi - y_lo) / 4.0e6)});
    x0_ = x_lo;
    y0_ = y_lo;
    bounds_ = {x_lo, y_lo, x_hi, y_hi};
    nx_ = static_cast<int>((x_hi - x_lo) / cell_) + 1;
    ny_ = static_cast<int>((y_hi - y_lo) / cell_) + 1;
    const auto cells_of = [&](const Disc& d, auto&& visit) {
      const int i0 = std::max(0, static_cast<int>((d.x - d.radius - x0_) / cell_));
      const int i1 = std::min(nx_ - 1, static_cast<int>((d.x + d.radius - x0_) / cell_));
      const int j0 = std::max(0, static_cast<int>((d.y - d.radius - y0_) / cell_));
      const int j1 = std::min(ny_ - 1, static_cast<int>((d.y + d.radius - y0_) / cell_));
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          visit(static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i));
        }
      }
    };
    cell_start_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 1, 0);
    for (const Disc& d : discs) cells_of(d, [&](std::size_t c) { ++cell_start_[c + 1]; });
    std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
    cell_items_.resize(cell_start_.back());
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < discs.size(); ++i) {
      cells_of(discs[i], [&](std::size_t c) { cell_items_[fill[c]++] = static_cast<std::uint32_t>(i); });
    }
  }

  // The discs listed in the cell that holds (x, y): every disc that covers the point, and some
  // that do not.
  std::span<const std::uint32_t> candidates(double x_m, double y_m) const {
    if (nx_ == 0) return {};
    const double fx = std::floor((x_m - x0_) / cell_), fy = std::floor((y_m - y0_) / cell_);
    if (!(fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_)) return {};
    const std::size_t c = static_cast<std::size_t>(fy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(fx);
    return std::span<const std::uint32_t>(cell_items_).subspan(cell_start_[c], cell_start_[c + 1] - cell_start_[c]);
  }

  WakeBounds bounds() const { return bounds_; }

 private:
  double cell_ = 1.0, x0_ = 0.0, y0_ = 0.0;
  int nx_ = 0, ny_ = 0;
  WakeBounds bounds_;
  std::vector<std::uint32_t> cell_start_, cell_items_;
};

}  // namespace littoral::wake
