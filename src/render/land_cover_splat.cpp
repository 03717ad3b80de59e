#include "render/land_cover_splat.hpp"

#include "core/log.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace littoral::render {
namespace {

int mip_count(int size) {
  int count = 1;
  while ((size >>= 1) > 0) ++count;
  return count;
}

// The anisotropy the driver gives for `wanted` (the scene's land_cover.anisotropy): its own
// limit, or 1 without the extension; told once when that is less.
float driver_anisotropy(int wanted) {
  if (wanted <= 1) return 1.0f;
  float limit = 1.0f;
  if (epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic") ||
      epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic")) {
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &limit);
  }
  const float given = std::min(static_cast<float>(wanted), limit);
  static bool told = false;
  if (given < static_cast<float>(wanted) && !told) {
    told = true;
    log::warn("land_cover.anisotropy = {}: this GL driver filters with at most {}", wanted, given);
  }
  return given;
}

// Repeating, trilinear, and anisotropic up to `anisotropy` (grazing views stay sharp).
void set_repeating_trilinear(GLuint texture, float anisotropy) {
  glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  if (anisotropy > 1.0f) glTextureParameterf(texture, GL_TEXTURE_MAX_ANISOTROPY, anisotropy);
}

}  // namespace

LandCoverSplat::LandCoverSplat(const lcc::MaterialTable& table, const SplatOptions& options,
                               bool with_visual)
    : options_(options) {
  const std::vector<lcc::RegionImage> regions = lcc::build_regions(table, options.regions, options.images);
  const int size = options.regions.size;
  const int channels = with_visual ? 4 : 1;
  regions_ = gl::Texture::create(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(regions_.name(), mip_count(size), with_visual ? GL_RGBA16F : GL_R16F, size, size,
                     kLayers);
  const std::size_t texels = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
  std::vector<float> layer(texels * static_cast<std::size_t>(channels));
  for (int code = 0; code < kLayers; ++code) {
    const bool known = static_cast<std::size_t>(code) < regions.size() && regions[static_cast<std::size_t>(code)].size == size;
    for (std::size_t t = 0; t < texels; ++t) {
      for (int c = 0; c < channels; ++c) {
        const int source = with_visual ? c : 3;  // without the visual pass: the variation alone
        layer[t * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)] =
            known ? regions[static_cast<std::size_t>(code)].rgba[4 * t + static_cast<std::size_t>(source)]
                  : (source == 3 ? 0.0f : 1.0f);
      }
    }
    glTextureSubImage3D(regions_.name(), 0, 0, 0, code, size, size, 1, with_visual ? GL_RGBA : GL_RED,
                        GL_FLOAT, layer.data());
  }
  glGenerateTextureMipmap(regions_.name());
  anisotropy_ = driver_anisotropy(options.anisotropy);
  set_repeating_trilinear(regions_.name(), anisotropy_);
  bytes_ = texels * kLayers * static_cast<std::size_t>(channels) * 2 * 4 / 3;

  // Boundary noise: two independent periodic fields over kNoiseCells cells, 2 texels a cell,
  // features of about one and two cells, each scaled to [-1, 1] and stored in [0, 1] (the
  // displacement reaches boundary_noise_cells).
  const int noise_px = 2 * kNoiseCells;
  std::vector<float> noise(static_cast<std::size_t>(noise_px) * noise_px * 2);
  for (std::size_t c = 0; c < 2; ++c) {
    std::vector<double> field(static_cast<std::size_t>(noise_px) * noise_px);
    double largest = 1e-12;
    const auto seed = options.regions.seed * 7 + c * 2;
    const lcc::PeriodicNoise coarse(kNoiseCells / 2, seed), fine(kNoiseCells, seed + 1);
    for (int y = 0; y < noise_px; ++y) {
      for (int x = 0; x < noise_px; ++x) {
        const double u = (x + 0.5) / noise_px * kNoiseCells, v = (y + 0.5) / noise_px * kNoiseCells;
        const double value = 0.67 * coarse(u / 2, v / 2) + 0.33 * fine(u, v);
        field[static_cast<std::size_t>(y * noise_px + x)] = value;
        largest = std::max(largest, std::abs(value));
      }
    }
    for (std::size_t p = 0; p < field.size(); ++p) {
      noise[2 * p + c] = static_cast<float>(0.5 + 0.5 * field[p] / largest);
    }
  }
  noise_ = gl::Texture::create(GL_TEXTURE_2D);
  glTextureStorage2D(noise_.name(), mip_count(noise_px), GL_RG16F, noise_px, noise_px);
  glTextureSubImage2D(noise_.name(), 0, 0, 0, noise_px, noise_px, GL_RG, GL_FLOAT, noise.data());
  glGenerateTextureMipmap(noise_.name());
  set_repeating_trilinear(noise_.name(), anisotropy_);
  bytes_ += noise.size() * 2 * 4 / 3;
}

void LandCoverSplat::bind(GLuint program, const glm::dvec3& camera_enu) const {
  glBindTextureUnit(kRegionUnit, regions_.name());
  glBindTextureUnit(kNoiseUnit, noise_.name());
  const double tile = options_.regions.tile_m;
  const auto wrapped = [tile](double v) { return static_cast<float>(v - tile * std::floor(v / tile)); };
  glProgramUniform2f(program, glGetUniformLocation(program, "region_origin_m"), wrapped(camera_enu.x),
                     wrapped(camera_enu.y));
  glProgramUniform1f(program, glGetUniformLocation(program, "tile_m"), static_cast<float>(tile));
  glProgramUniform1f(program, glGetUniformLocation(program, "splat_amplitude"),
                     static_cast<float>(options_.boundary_noise_cells));
}

}  // namespace littoral::render
