#include "radiometry/sky_map.hpp"

#include "core/check.hpp"
#include "core/error.hpp"
#include "core/image_files.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace littoral::radiometry {
namespace {

struct FaceCoordinates {
  int face;
  double s, t;  // in [0, 1]
};

// OpenGL's cube-map selection (the GL 4.5 specification, table 8.19).
FaceCoordinates face_of(const glm::dvec3& d) {
  const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  int face;
  double sc, tc, ma;
  if (ax >= ay && ax >= az) {
    face = d.x > 0 ? 0 : 1, ma = ax, sc = d.x > 0 ? -d.z : d.z, tc = -d.y;
  } else if (ay >= az) {
    face = d.y > 0 ? 2 : 3, ma = ay, sc = d.x, tc = d.y > 0 ? d.z : -d.z;
  } else {
    face = d.z > 0 ? 4 : 5, ma = az, sc = d.z > 0 ? d.x : -d.x, tc = -d.y;
  }
  return {face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)};
}

}  // namespace

glm::dvec3 SkyMap::texel_direction(int face, int i, int j, int size) {
  const double sc = 2.0 * (i + 0.5) / size - 1.0, tc = 2.0 * (j + 0.5) / size - 1.0;
  glm::dvec3 d;
  switch (face) {
    case 0: d = {1.0, -tc, -sc}; break;
    case 1: d = {-1.0, -tc, sc}; break;
    case 2: d = {sc, 1.0, tc}; break;
    case 3: d = {sc, -1.0, -tc}; break;
    case 4: d = {sc, -tc, 1.0}; break;
    default: d = {-sc, -tc, -1.0}; break;
  }
  return glm::normalize(d);
}

double SkyMap::texel_solid_angle(int i, int j, int size) {
  // The solid angle the face's corner rectangle [0, x] x [0, y] (at unit distance) subtends is
  // atan(x y / sqrt(1 + x^2 + y^2)); a texel is the signed sum over its four corners.
  const auto corner = [](double x, double y) { return std::atan2(x * y, std::sqrt(1.0 + x * x + y * y)); };
  const double x0 = 2.0 * i / size - 1.0, x1 = 2.0 * (i + 1) / size - 1.0;
  const double y0 = 2.0 * j / size - 1.0, y1 = 2.0 * (j + 1) / size - 1.0;
  return corner(x1, y1) - corner(x0, y1) - corner(x1, y0) + corner(x0, y0);
}

SkyMap SkyMap::from_function(int size, int channels,
                             const std::function<void(const glm::dvec3&, float*)>& f) {
  LITTORAL_CHECK(size >= 2 && channels >= 1 && channels <= 4, "a sky map of 2+ texels, 1-4 channels");
  SkyMap map;
  map.size_ = size;
  map.channels_ = channels;
  for (int k = 0; k < 6; ++k) {
    std::vector<float>& face = map.faces_[static_cast<std::size_t>(k)];
    face.assign(static_cast<std::size_t>(size) * size * channels, 0.0f);
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        f(texel_direction(k, i, j, size), &face[(static_cast<std::size_t>(j) * size + i) * channels]);
      }
    }
  }
  return map;
}

double SkyMap::at(const glm::dvec3& direction, int channel) const {
  const FaceCoordinates c = face_of(direction);
  const std::vector<float>& face = faces_[static_cast<std::size_t>(c.face)];
  const double x = std::clamp(c.s * size_ - 0.5, 0.0, size_ - 1.0);
  const double y = std::clamp(c.t * size_ - 0.5, 0.0, size_ - 1.0);
  const int x0 = std::min(static_cast<int>(x), size_ - 2), y0 = std::min(static_cast<int>(y), size_ - 2);
  const double fx = x - x0, fy = y - y0;
  const auto texel = [&](int i, int j) {
    return static_cast<double>(face[(static_cast<std::size_t>(j) * size_ + i) * channels_ + channel]);
  };
  return (1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
         fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1));
}

double SkyMap::hemispherical_mean(int channel) const {
  // Each texel's solid angle (the cube's area element over r^3) times cos(zenith).
  double weighted = 0.0, weight = 0.0;
  const double texel_area = 4.0 / (static_cast<double>(size_) * size_);
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < size_; ++j) {
      for (int i = 0; i < size_; ++i) {
        const glm::dvec3 d = texel_direction(k, i, j, size_);
        if (d.z <= 0.0) continue;
        const double sc = 2.0 * (i + 0.5) / size_ - 1.0, tc = 2.0 * (j + 0.5) / size_ - 1.0;
        const double solid_angle = texel_area / std::pow(1.0 + sc * sc + tc * tc, 1.5);
        const double w = solid_angle * d.z;
        weighted += w * faces_[static_cast<std::size_t>(k)][(static_cast<std::size_t>(j) * size_ + i) * channels_ + channel];
        weight += w;
      }
    }
  }
  return weighted / weight;
}

SkyMap SkyMap::from_lat_long(const std::filesystem::path& path, int size, int channels) {
  const image_files::ReadImage image = image_files::codec().read(path.string());
  if (!image.opened) throw DataError(path, "cannot read the sky image: " + image.error);
  if (image.width != 2 * image.height || image.height < 2) {
    throw DataError(path, "a latitude-longitude sky image must be twice as wide as high, found " +
                              std::to_string(image.width) + " x " + std::to_string(image.height));
  }
  if (!image.read) throw DataError(path, "cannot read the sky image's pixels: " + image.error);
  const std::vector<float>& pixels = image.pixels;
  const int w = image.width, h = image.height, n = image.channels;
  return from_function(size, channels, [&](const glm::dvec3& d, float* out) {
    const double azimuth = std::atan2(d.x, d.y);  // clockwise from north
    const double zenith = std::acos(std::clamp(d.z, -1.0, 1.0));
    const double u = std::fmod(azimuth / (2.0 * std::numbers::pi) + 1.0, 1.0) * w;
    const double v = zenith / std::numbers::pi * h;
    const int x = std::min(static_cast<int>(u), w - 1), y = std::min(static_cast<int>(v), h - 1);
    for (int c = 0; c < channels; ++c) {
      out[c] = pixels[(static_cast<std::size_t>(y) * w + x) * n + static_cast<std::size_t>(std::min(c, n - 1))];
    }
  });
}

SkyMap procedural_infrared_sky(double air_band_radiance, double hemispherical_emissivity, int size) {
  LITTORAL_CHECK(hemispherical_emissivity >= 0.0 && hemispherical_emissivity <= 1.0,
                 "a sky emissivity in [0, 1]");
  // The slab's cosine-weighted mean emissivity, 2 int_0^1 (1 - (1 - eps0)^(1/mu)) mu dmu
  // (midpoint rule in mu = cos(zenith)).
  const auto mean_emissivity = [](double eps0) {
    constexpr int kSteps = 400;
    double sum = 0.0;
    for (int k = 0; k < kSteps; ++k) {
      const double mu = (k + 0.5) / kSteps;
      sum += (1.0 - std::pow(1.0 - eps0, 1.0 / mu)) * mu;
    }
    return 2.0 * sum / kSteps;
  };
  // Bisection on the zenith emissivity: the mean grows with it.
  double lo = 0.0, hi = hemispherical_emissivity;
  for (int k = 0; k < 50; ++k) {
    const double mid = 0.5 * (lo + hi);
    (mean_emissivity(mid) < hemispherical_emissivity ? lo : hi) = mid;
  }
  const double eps0 = 0.5 * (lo + hi);
  return SkyMap::from_function(size, 1, [&](const glm::dvec3& d, float* out) {
    const double e = d.z > 1e-6 ? 1.0 - std::pow(1.0 - eps0, 1.0 / d.z) : 1.0;
    out[0] = static_cast<float>(air_band_radiance * e);
  });
}

}  // namespace littoral::radiometry
