#pragma once
// The GPU side of land-cover splatting (shaders/reference_terrain.frag with
// SPLAT): every material class's tileable region (lcc/region_texture.hpp) in one mipmapped,
// repeating texture array (layer = class code; RGBA16F with the visual pass — albedo multiplier
// and variation — R16F variation alone without it, so a scene without a visual image builds no
// visual attribute set), and a periodic two-channel noise texture that displaces the class
// boundaries. GL code only moves data: the regions are made on the CPU.

#include "gl/objects.hpp"
#include "lcc/region_texture.hpp"
#include "lcc/material_class.hpp"

#include <glm/vec3.hpp>

#include <filesystem>
#include <map>

namespace littoral::render {

struct SplatOptions {
  lcc::RegionOptions regions;
  std::map<lcc::Material, std::filesystem::path> images;  // user regions by class
  double boundary_noise_cells = 0.75;  // the largest displacement of a boundary
  int anisotropy = 8;                  // the largest of the textures' filtering (1: trilinear)
};

class LandCoverSplat {
 public:
  static constexpr int kLayers = 32;         // class codes 0..31 (lcc::Material)
  static constexpr int kNoiseCells = 64;     // the boundary noise repeats every 64 level cells
  static constexpr int kRegionUnit = 2;      // texture units (unit 0: levels, 1: classes)
  static constexpr int kNoiseUnit = 3;

  LandCoverSplat(const lcc::MaterialTable& table, const SplatOptions& options, bool with_visual);

  // Binds both textures and sets the per-frame uniforms of `program` for a camera at `camera_enu`.
  void bind(GLuint program, const glm::dvec3& camera_enu) const;
  std::size_t gpu_bytes() const { return bytes_; }
  const SplatOptions& options() const { return options_; }
  // The largest anisotropy the textures are filtered with: options().anisotropy, or the GL
  // driver's limit where that is lower (1: trilinear).
  float anisotropy() const { return anisotropy_; }

 private:
  SplatOptions options_;
  float anisotropy_ = 1.0f;
  gl::Texture regions_;
  gl::Texture noise_;
  std::size_t bytes_ = 0;
};

}  // namespace littoral::render
