#include "vessel/wake_sources.hpp"

#include "vessel/detail/immersed.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace littoral::vessel {

void WakeAccumulator::add_step(const HullMesh& hull, const HullPose& pose, const WaterSurface& water,
                               double dt_s) {
  std::vector<detail::Corner> corners(hull.vertices.size());
  for (std::size_t i = 0; i < hull.vertices.size(); ++i) {
    const glm::dvec3 p = pose.origin + pose.orientation * hull.vertices[i];
    const WaterState s = water.at(p.x, p.y);
    corners[i] = {p, s.height_m - p.z, s.velocity};
  }
  const glm::dvec3 port = pose.orientation * glm::dvec3(0.0, 1.0, 0.0);
  const double port_norm = std::hypot(port.x, port.y);
  if (port_norm > 1e-9) port_x_ = port.x / port_norm, port_y_ = port.y / port_norm;
  const glm::dquat to_body = glm::conjugate(pose.orientation);
  std::array<detail::Corner, 4> part;
  for (const auto& t : hull.triangles) {
    const int count = detail::clip({corners[t[0]], corners[t[1]], corners[t[2]]}, part);
    for (int k = 1; k + 1 < count; ++k) {
      const detail::Corner& a = part[0];
      const detail::Corner& b = part[static_cast<std::size_t>(k)];
      const detail::Corner& c = part[static_cast<std::size_t>(k) + 1];
      const glm::dvec3 area_vector = 0.5 * glm::cross(b.position - a.position, c.position - a.position);
      const double area = glm::length(area_vector);
      if (!(area > 1e-14)) continue;
      const glm::dvec3 n = area_vector / area;
      const glm::dvec3 centre = (a.position + b.position + c.position) / 3.0;
      const glm::dvec3 water_v = (a.water_velocity + b.water_velocity + c.water_velocity) / 3.0;
      const glm::dvec3 v = pose.velocity + glm::cross(pose.angular_velocity, centre - pose.cog) - water_v;
      const double dv = area * glm::dot(v, n) * dt_s;
      if (dv == 0.0) continue;
      const bool starboard = (to_body * n).y < 0.0;
      Bin& bin = bins_[static_cast<std::size_t>((starboard ? 2 : 0) + (dv > 0.0 ? 0 : 1))];
      const double w = std::abs(dv);
      bin.volume += dv;
      bin.weight += w;
      bin.x += w * centre.x;
      bin.y += w * centre.y;
      bin.vx += w * v.x;
      bin.vy += w * v.y;
      swept_m3_ += dv;
      swept_abs_m3_ += w;
    }
  }
}

std::vector<wake::WakeSource> WakeAccumulator::take(int owner, double rest_wavelength_m) {
  std::vector<wake::WakeSource> out;
  for (std::size_t b = 0; b < bins_.size(); ++b) {
    const Bin& bin = bins_[b];
    if (!(bin.weight > 0.0)) continue;
    const double side = b < 2 ? 1.0 : -1.0;
    wake::WakeSource s;
    s.volume_m3 = bin.volume;
    s.x_m = bin.x / bin.weight;
    s.y_m = bin.y / bin.weight;
    s.vx_mps = bin.vx / bin.weight;
    s.vy_mps = bin.vy / bin.weight;
    s.side_x = side * port_x_;
    s.side_y = side * port_y_;
    s.rest_wavelength_m = rest_wavelength_m;
    s.owner = owner;
    s.bin = static_cast<int>(b);
    out.push_back(s);
  }
  bins_ = {};
  return out;
}

}  // namespace littoral::vessel
