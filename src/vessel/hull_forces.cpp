#include "vessel/hull_forces.hpp"

#include "vessel/detail/immersed.hpp"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace littoral::vessel {
namespace {

using detail::Corner;
using detail::clip;

void immersed_triangle(const Corner& a, const Corner& b, const Corner& c, const HullPose& pose,
                       const WaterProperties& w, const DragCoefficients& k, bool with_drag,
                       HullForces& out) {
  const glm::dvec3 area_vector = 0.5 * glm::cross(b.position - a.position, c.position - a.position);
  const double area = glm::length(area_vector);
  if (!(area > 1e-14)) return;
  const glm::dvec3 n = area_vector / area;
  const double rg = w.density_kg_m3 * w.gravity_m_s2;
  const double pa = rg * a.depth, pb = rg * b.depth, pc = rg * c.depth;
  // Integral of p and of p x over the triangle for linear p (exact).
  const double p0 = area * (pa + pb + pc) / 3.0;
  const glm::dvec3 p1 = area / 12.0 *
                        ((pa + pb + pc) * (a.position + b.position + c.position) +
                         pa * a.position + pb * b.position + pc * c.position);
  out.hydrostatic.force -= p0 * n;
  out.hydrostatic.torque -= glm::cross(p1 - p0 * pose.cog, n);
  out.immersed_area_m2 += area;
  // Calm-water diagnostics: V = -int d n_z dA, int (z - eta) dV = int d^2 / 2 n_z dA.
  const double da = a.depth, db = b.depth, dc = c.depth;
  out.displaced_volume_m3 -= area * (da + db + dc) / 3.0 * n.z;
  out.displaced_z_moment_m4 +=
      0.5 * area / 6.0 * (da * da + db * db + dc * dc + da * db + db * dc + dc * da) * n.z;
  if (!with_drag) return;
  const glm::dvec3 centre = (a.position + b.position + c.position) / 3.0;
  const glm::dvec3 water = (a.water_velocity + b.water_velocity + c.water_velocity) / 3.0;
  const glm::dvec3 v = pose.velocity + glm::cross(pose.angular_velocity, centre - pose.cog) - water;
  const double vn = glm::dot(v, n);
  const glm::dvec3 vt = v - vn * n;
  const double half_rho_a = 0.5 * w.density_kg_m3 * area;
  glm::dvec3 f = (vn > 0.0 ? -k.pressure : k.suction) * half_rho_a * vn * vn * n;
  f -= k.friction * half_rho_a * glm::length(vt) * vt;
  out.drag.force += f;
  out.drag.torque += glm::cross(centre - pose.cog, f);
}

}  // namespace

HullForces hull_forces(const HullMesh& hull, const HullPose& pose, const WaterSurface& water,
                       const WaterProperties& properties, const DragCoefficients& drag,
                       bool with_drag) {
  std::vector<Corner> corners(hull.vertices.size());
  for (std::size_t i = 0; i < hull.vertices.size(); ++i) {
    const glm::dvec3 p = pose.origin + pose.orientation * hull.vertices[i];
    const WaterState s = water.at(p.x, p.y);
    corners[i] = {p, s.height_m - p.z, s.velocity};
  }
  HullForces out;
  std::array<Corner, 4> part;
  for (const auto& t : hull.triangles) {
    const int count = clip({corners[t[0]], corners[t[1]], corners[t[2]]}, part);
    for (int k = 1; k + 1 < count; ++k) {
      immersed_triangle(part[0], part[static_cast<std::size_t>(k)],
                        part[static_cast<std::size_t>(k) + 1], pose, properties, drag, with_drag,
                        out);
    }
  }
  return out;
}

}  // namespace littoral::vessel
