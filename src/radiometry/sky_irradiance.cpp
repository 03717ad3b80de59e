#include "radiometry/sky_irradiance.hpp"

#include "core/check.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace littoral::radiometry {

namespace {

double view_factor(const glm::dvec3& normal) {
  return std::numbers::pi * 0.5 * (1.0 + std::clamp(normal.z, -1.0, 1.0));
}

struct SkyTexel {
  glm::dvec3 direction;
  double solid_angle;
  double radiance;
};

// The texels above the horizon, with their directions and exact solid angles.
std::vector<SkyTexel> upper_texels(const SkyMap& sky, int channel) {
  LITTORAL_CHECK(channel >= 0 && channel < sky.channels(), "a channel of the sky map");
  const int size = sky.size();
  std::vector<SkyTexel> texels;
  for (int k = 0; k < 5; ++k) {  // the -Z face (k = 5) lies wholly below the horizon
    const std::vector<float>& face = sky.face(k);
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        const glm::dvec3 d = SkyMap::texel_direction(k, i, j, size);
        if (d.z <= 0.0) continue;
        texels.push_back({d, SkyMap::texel_solid_angle(i, j, size),
                          face[(static_cast<std::size_t>(j) * size + i) * sky.channels() + channel]});
      }
    }
  }
  return texels;
}

// The cosine-weighted mean radiance of the sky above the horizon and in front of the normal.
double visible_mean(const std::vector<SkyTexel>& texels, const glm::dvec3& normal) {
  double weighted = 0.0, weight = 0.0;
  for (const SkyTexel& t : texels) {
    const double cosine = glm::dot(normal, t.direction);
    if (cosine <= 0.0) continue;
    weighted += t.solid_angle * cosine * t.radiance;
    weight += t.solid_angle * cosine;
  }
  return weight > 0.0 ? weighted / weight : 0.0;
}

}  // namespace

double sky_irradiance(const SkyMap& sky, const glm::dvec3& normal, int channel) {
  return visible_mean(upper_texels(sky, channel), normal) * view_factor(normal);
}

SkyIrradiance::SkyIrradiance(const SkyMap& sky, int size, int channel) {
  const std::vector<SkyTexel> texels = upper_texels(sky, channel);
  mean_ = SkyMap::from_function(size, 1, [&](const glm::dvec3& n, float* out) {
    out[0] = static_cast<float>(visible_mean(texels, n));
  });
}

double SkyIrradiance::at(const glm::dvec3& normal) const {
  return mean_.at(normal) * view_factor(normal);
}

}  // namespace littoral::radiometry
