#pragma once
// Tileable representative regions: per material class a small periodic
// attribute texture that the land pass tiles in world space and splats across class boundaries
// (shaders/reference_terrain.frag). A region is synthesized from periodic gradient noise (fBm
// whose lattice periods divide the tile, so it wraps seamlessly) with the class's contrast and
// feature size (material table), or read from a user image through OpenImageIO and refused
// unless it wraps seamlessly. Texel: RGB = multiplier of the class's visual albedo, A = the
// class's attribute variation v in [-1, 1]: temperature T + temperature_contrast_k v, laser
// reflectance rho (1 + texture_contrast v). Means are exactly 1 and 0 over the tile, so the
// coarsest mipmap — what a distant surface sees — is the class's table value. Plain C++.

#include "lcc/material_table.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <vector>

namespace littoral::lcc {

struct RegionOptions {
  int size = 128;        // texels a side, a power of two in [8, 1024]
  double tile_m = 64.0;  // world size of one tile; the pattern repeats with this period
  std::uint64_t seed = 1;
};

struct RegionImage {
  int size = 0;
  std::vector<float> rgba;  // size x size x 4, row-major from texel (0, 0)

  float at(int x, int y, int channel) const {
    return rgba[4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(size) +
                     static_cast<std::size_t>(x)) + static_cast<std::size_t>(channel)];
  }
};

// Periodic gradient (Perlin) noise with period `period` lattice cells in x and y, about [-1, 1].
double periodic_noise(double x, double y, int period, std::uint64_t seed);

// The same noise with its period x period gradients drawn once, for a field of many samples:
// the same values as periodic_noise to the last bit, without a hash, a sine and a cosine for
// each of a sample's four corners.
class PeriodicNoise {
 public:
  PeriodicNoise(int period, std::uint64_t seed);
  double operator()(double x, double y) const;

 private:
  int period_;
  std::vector<double> cos_, sin_;  // per lattice node, row-major
};

RegionImage synthesize_region(const MaterialProperties& material, const RegionOptions& options);

// How much larger the jump across the tile's wrap is than between neighbours inside it (mean
// absolute luminance differences; ~1 for a seamless image, several for a cut-out photograph).
double seam_ratio(int width, int height, const std::vector<float>& luminance);
constexpr double kMaxSeamRatio = 2.0;

// A user image as a region: resampled periodically to options.size; RGB = each channel over its
// mean (the table gives the class's mean colour, the image its pattern), A = its luminance
// pattern normalised to [-1, 1]. 8- and 16-bit images are taken as sRGB, float ones as linear.
// Throws DataError naming the file when it cannot be read or does not wrap seamlessly.
RegionImage region_from_image(const std::filesystem::path& path, const RegionOptions& options);

// Every class's region, by material code (index 0, no class, stays empty): synthesized unless
// `images` names a file for the class.
std::vector<RegionImage> build_regions(const MaterialTable& table, const RegionOptions& options,
                                       const std::map<Material, std::filesystem::path>& images);

}  // namespace littoral::lcc
