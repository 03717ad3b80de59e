#include "geo/frame_lattice.hpp"

#include "core/check.hpp"

#include <GeographicLib/Math.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace littoral::geo {
namespace {

using Values = FrameLattice::Rectangle::Values;
constexpr int kValues = static_cast<int>(std::tuple_size_v<Values>);

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

// Catmull-Rom weights of the nodes at -1, 0, 1, 2 for a point at t in [0, 1) past node 0:
// exact at the nodes, and for any quadratic.
std::array<double, 4> catmull_rom(double t) {
  const double t2 = t * t, t3 = t2 * t;
  return {0.5 * (-t3 + 2.0 * t2 - t), 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0), 0.5 * (-3.0 * t3 + 4.0 * t2 + t),
          0.5 * (t3 - t2)};
}

Values pack(const LatticeGeodesy& g, double anchor_lon_deg) {
  return {g.lat_deg, GeographicLib::Math::AngNormalize(g.lon_deg - anchor_lon_deg),
          g.enu.x, g.enu.y, g.enu.z, g.up.x, g.up.y, g.up.z,
          g.d_dx.x, g.d_dx.y, g.d_dx.z, g.d_dy.x, g.d_dy.y, g.d_dy.z};
}

LatticeGeodesy unpack(const Values& v, double anchor_lon_deg) {
  LatticeGeodesy g;
  g.lat_deg = v[0];
  g.lon_deg = GeographicLib::Math::AngNormalize(anchor_lon_deg + v[1]);
  g.enu = {v[2], v[3], v[4]};
  g.up = {v[5], v[6], v[7]};
  g.d_dx = {v[8], v[9], v[10]};
  g.d_dy = {v[11], v[12], v[13]};
  return g;
}

}  // namespace

FrameLattice::FrameLattice(const SceneFrame& frame, double spacing_m, double offset_m, int stride,
                           bool with_jacobian)
    : frame_(&frame), spacing_m_(spacing_m), offset_m_(offset_m), stride_(stride),
      with_jacobian_(with_jacobian) {
  LITTORAL_CHECK(stride >= 1, "a lattice's node stride is at least 1");
  LITTORAL_CHECK(spacing_m > 0.0, "a lattice's spacing is positive");
}

int FrameLattice::stride_for(double spacing_m, double max_node_m) {
  int stride = 1;
  while (stride < 64 && 2.0 * stride * spacing_m <= max_node_m) stride *= 2;
  return stride;
}

LatticeGeodesy FrameLattice::exact(std::int64_t i, std::int64_t j) const {
  const LocalPosition at{static_cast<double>(i) * spacing_m_ + offset_m_,
                         static_cast<double>(j) * spacing_m_ + offset_m_, 0.0};
  LatticeGeodesy g;
  const GeodeticPosition geodetic = frame_->to_geodetic(at);
  g.lat_deg = geodetic.lat_deg;
  g.lon_deg = geodetic.lon_deg;
  g.enu = frame_->to_enu(geodetic);
  if (with_jacobian_) {
    glm::dmat3 jacobian;
    frame_->local_to_enu(at, jacobian);
    g.d_dx = jacobian[0];
    g.d_dy = jacobian[1];
    g.up = jacobian[2];
  } else {
    g.up = frame_->level_frame_in_enu(geodetic)[2];
  }
  return g;
}

FrameLattice::Rectangle FrameLattice::rectangle(std::int64_t x0, std::int64_t y0, int width,
                                                int height) const {
  Rectangle r(*this, x0, y0, width);
  if (stride_ == 1) return r;
  // The nodes around the rectangle: node (a, b) is lattice point (a stride, b stride).
  r.a0_ = floor_div(x0, stride_) - 1;
  r.b0_ = floor_div(y0, stride_) - 1;
  const std::int64_t a1 = floor_div(x0 + width - 1, stride_) + 2, b1 = floor_div(y0 + height - 1, stride_) + 2;
  r.columns_ = static_cast<std::size_t>(a1 - r.a0_ + 1);
  const auto rows = static_cast<std::size_t>(b1 - r.b0_ + 1);
  const double anchor_lon = frame_->anchor().lon_deg;
  r.nodes_.resize(r.columns_ * rows);
  for (std::size_t b = 0; b < rows; ++b) {
    for (std::size_t a = 0; a < r.columns_; ++a) {
      const auto node = exact((r.a0_ + static_cast<std::int64_t>(a)) * stride_,
                              (r.b0_ + static_cast<std::int64_t>(b)) * stride_);
      r.nodes_[b * r.columns_ + a] = pack(node, anchor_lon);
    }
  }
  r.row_values_.resize(r.columns_);
  return r;
}

FrameLattice::Rectangle::Rectangle(const FrameLattice& lattice, std::int64_t x0, std::int64_t y0, int width)
    : lattice_(&lattice), x0_(x0), y0_(y0), row_(static_cast<std::size_t>(width)) {}

const std::vector<LatticeGeodesy>& FrameLattice::Rectangle::row(int j) {
  const FrameLattice& l = *lattice_;
  const std::int64_t y = y0_ + j;
  const auto width = static_cast<std::int64_t>(row_.size());
  if (l.stride_ == 1) {
    for (std::int64_t i = 0; i < width; ++i) row_[static_cast<std::size_t>(i)] = l.exact(x0_ + i, y);
    return row_;
  }
  const int values = l.with_jacobian_ ? kValues : 8;
  const std::int64_t b = floor_div(y, l.stride_);
  const auto wy = catmull_rom(static_cast<double>(y - b * l.stride_) / l.stride_);
  const auto first_row = static_cast<std::size_t>(b - 1 - b0_);
  for (std::size_t a = 0; a < columns_; ++a) {
    Values& v = row_values_[a];
    v.fill(0.0);
    for (std::size_t k = 0; k < 4; ++k) {
      const Values& node = nodes_[(first_row + k) * columns_ + a];
      for (int q = 0; q < values; ++q) v[static_cast<std::size_t>(q)] += wy[k] * node[static_cast<std::size_t>(q)];
    }
  }
  const double anchor_lon = l.frame_->anchor().lon_deg;
  for (std::int64_t i = 0; i < width; ++i) {
    const std::int64_t x = x0_ + i, a = floor_div(x, l.stride_);
    const auto wx = catmull_rom(static_cast<double>(x - a * l.stride_) / l.stride_);
    const auto first_column = static_cast<std::size_t>(a - 1 - a0_);
    Values v{};
    for (std::size_t k = 0; k < 4; ++k) {
      const Values& node = row_values_[first_column + k];
      for (int q = 0; q < values; ++q) v[static_cast<std::size_t>(q)] += wx[k] * node[static_cast<std::size_t>(q)];
    }
    row_[static_cast<std::size_t>(i)] = unpack(v, anchor_lon);
  }
  return row_;
}

std::vector<LatticeGeodesy> FrameLattice::evaluate(std::int64_t x0, std::int64_t y0, int width,
                                                   int height) const {
  std::vector<LatticeGeodesy> out;
  out.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  Rectangle r = rectangle(x0, y0, width, height);
  for (int j = 0; j < height; ++j) {
    const auto& row = r.row(j);
    out.insert(out.end(), row.begin(), row.end());
  }
  return out;
}

}  // namespace littoral::geo
