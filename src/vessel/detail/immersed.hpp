#pragma once
// The immersed part of a hull facet: its corners with their depth below the water surface, and
// the clip of a triangle at depth 0 (the surface taken linear between the corners). Shared by
// the hull forces and the wake's sources.

#include <glm/vec3.hpp>

#include <array>

namespace littoral::vessel::detail {

struct Corner {
  glm::dvec3 position;
  double depth;            // below the surface; >= 0 on the immersed part
  glm::dvec3 water_velocity;
};

// The immersed part of triangle (a, b, c): up to four corners, in order; returns their count.
inline int clip(const std::array<Corner, 3>& in, std::array<Corner, 4>& out) {
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    const Corner& p = in[static_cast<std::size_t>(i)];
    const Corner& q = in[static_cast<std::size_t>((i + 1) % 3)];
    if (p.depth >= 0.0) out[static_cast<std::size_t>(count++)] = p;
    if ((p.depth >= 0.0) != (q.depth >= 0.0)) {
      const double t = p.depth / (p.depth - q.depth);
      out[static_cast<std::size_t>(count++)] = {p.position + t * (q.position - p.position), 0.0,
                                                 p.water_velocity + t * (q.water_velocity - p.water_velocity)};
    }
  }
  return count;
}

}  // namespace littoral::vessel::detail
