#include "clipmap/culling.hpp"

#include <algorithm>
#include <array>

namespace littoral::clipmap {

bool outside_frustum(const glm::dmat4& view_projection, const Box& box) {
  std::array<glm::dvec4, 8> corners;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p{c & 1 ? box.hi.x : box.lo.x, c & 2 ? box.hi.y : box.lo.y,
                       c & 4 ? box.hi.z : box.lo.z};
    corners[static_cast<std::size_t>(c)] = view_projection * glm::dvec4(p, 1.0);
  }
  // Planes: x >= -w, x <= w, y >= -w, y <= w, w > 0 (in front of the camera).
  auto all_outside = [&](auto&& outside) {
    return std::all_of(corners.begin(), corners.end(), outside);
  };
  return all_outside([](const glm::dvec4& v) { return v.x < -v.w; }) ||
         all_outside([](const glm::dvec4& v) { return v.x > v.w; }) ||
         all_outside([](const glm::dvec4& v) { return v.y < -v.w; }) ||
         all_outside([](const glm::dvec4& v) { return v.y > v.w; }) ||
         all_outside([](const glm::dvec4& v) { return v.w <= 0.0; });
}

Box region_box(const LevelLayout& level, const Region& region, double cell_m,
               const glm::dvec3& camera_enu, const DeltaBounds& bounds) {
  const double x0 = static_cast<double>(level.origin.x + region.x) * cell_m - camera_enu.x;
  const double y0 = static_cast<double>(level.origin.y + region.y) * cell_m - camera_enu.y;
  Box box;
  box.lo = {x0 + bounds.lo[0], y0 + bounds.lo[1], bounds.lo[2] - camera_enu.z};
  box.hi = {x0 + region.width * cell_m + bounds.hi[0], y0 + region.height * cell_m + bounds.hi[1],
            bounds.hi[2] - camera_enu.z};
  return box;
}

DeltaBounds merged(const DeltaBounds& a, const DeltaBounds& b) {
  if (!a.any) return b;
  if (!b.any) return a;
  DeltaBounds m = a;
  for (std::size_t k = 0; k < 3; ++k) {
    m.lo[k] = std::min(a.lo[k], b.lo[k]);
    m.hi[k] = std::max(a.hi[k], b.hi[k]);
  }
  return m;
}

Pieces cull_pieces(const Region& r) {
  const int k = std::min(std::min(r.width, r.height) / kCullPieceCells, kCullPiecesMax);
  Pieces out;
  if (r.kind != RegionKind::kBlock || k < 2) {
    out.push_back(r);
    return out;
  }
  for (int j = 0; j < k; ++j) {
    const int y0 = r.height * j / k, y1 = r.height * (j + 1) / k;
    for (int i = 0; i < k; ++i) {
      const int x0 = r.width * i / k, x1 = r.width * (i + 1) / k;
      out.push_back({r.kind, r.x + x0, r.y + y0, x1 - x0, y1 - y0});
    }
  }
  return out;
}

}  // namespace littoral::clipmap
