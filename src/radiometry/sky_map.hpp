#pragma once
// Sky radiance by direction as a cubemap: six square faces over the ENU unit
// cube, with OpenGL's face order and texel orientation (cube x, y, z = east, north, up), so the
// same faces sample identically on the CPU (the IR passes, bilinear within a face) and in a GL
// cubemap. Made procedurally — the clear-sky IR model below — or resampled from a user's
// latitude-longitude radiance image (OpenImageIO: width twice the height, top row the zenith,
// left edge north, azimuth clockwise; the format HDR sky captures and radiance-map tools
// write). Plain C++.
//
// Procedural IR sky: L(theta) = B(T_air) (1 - (1 - eps0)^(sec theta)) above the horizon (an
// isothermal slab whose optical depth grows with the air mass), B(T_air) at and below it, with
// eps0 chosen so that the cosine-weighted mean over the upper hemisphere — what a Lambertian
// surface reflects — is the scene's sky emissivity times B(T_air).

#include <array>
#include <filesystem>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

namespace littoral::radiometry {

class SkyMap {
 public:
  // A map of `size` x `size` faces with `channels` values a texel, from f(unit ENU direction).
  static SkyMap from_function(int size, int channels,
                              const std::function<void(const glm::dvec3&, float*)>& f);
  // Throws DataError naming the file when it cannot be read or is not twice as wide as high.
  static SkyMap from_lat_long(const std::filesystem::path& path, int size, int channels);

  int size() const { return size_; }
  int channels() const { return channels_; }
  // Face k (GL order +X, -X, +Y, -Y, +Z, -Z), rows from t = 0.
  const std::vector<float>& face(int k) const { return faces_[static_cast<std::size_t>(k)]; }
  // Bilinear within the face the direction meets; channel c.
  double at(const glm::dvec3& direction, int channel = 0) const;
  // The cosine-weighted mean over the upper hemisphere (pi times it is the irradiance on a
  // level surface), by quadrature over the texels.
  double hemispherical_mean(int channel = 0) const;

  // The unit direction through texel centre (i, j) of face k.
  static glm::dvec3 texel_direction(int face, int i, int j, int size);
  // The exact solid angle (sr) of texel (i, j) of any face: the six faces' texels sum to 4 pi.
  static double texel_solid_angle(int i, int j, int size);

 private:
  int size_ = 0;
  int channels_ = 0;
  std::array<std::vector<float>, 6> faces_;
};

// The procedural IR sky of one band (the model above).
SkyMap procedural_infrared_sky(double air_band_radiance, double hemispherical_emissivity, int size);

}  // namespace littoral::radiometry
