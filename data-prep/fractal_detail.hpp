#pragma once
// A DEM refined by an integer factor with seeded fractal detail: the benchmark's "large package",
// after the terrain synthesis of Losasso & Hoppe 2004 (coarse terrain plus
// random detail at the finer levels, with a magnitude that continues the coarse data's). Each
// refined cell is the Catmull-Rom bicubic value of the source at its centre plus, for each
// octave k = 1 .. log2(factor) (wavelength s / 2^k, s the source's cell), smoothly interpolated
// value noise whose lattice values are normal with standard deviation a_k = sigma_s 2^(-k H):
// sigma_s is the source's own finest-scale roughness (the RMS of each valid cell minus the mean
// of its four neighbours) and H the Hurst exponent. A plane has no roughness and refines to
// itself exactly. The noise is a pure function of (seed, octave, lattice node), so the result
// does not depend on tiling or threads. No-data (NaN) cells stay no-data at the refined
// resolution; a refined cell next to one falls back from bicubic to the valid cells' bilinear.
// Plain C++ plus GDAL for the GeoTIFF in and out.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace littoral::prep {

struct FloatGrid {
  int width = 0;
  int height = 0;
  std::vector<float> values;  // row-major, north row first; NaN = no data
  float at(int x, int y) const { return values[static_cast<std::size_t>(y) * width + x]; }
};

struct DetailOptions {
  int factor = 8;            // a power of two, 1 ... 64
  std::uint64_t seed = 1;
  double hurst = 0.8;        // detail amplitude falls as wavelength^H
};

// The source's finest-scale roughness sigma_s (metres), as defined above.
double grid_roughness(const FloatGrid& grid);

FloatGrid refine_with_detail(const FloatGrid& source, const DetailOptions& options);

// Reads band 1 of the GeoTIFF `in` (its no-data value becomes NaN) and writes the refined grid
// to `out` (tiled, DEFLATE) with the same CRS, the pixel size divided by the factor and the
// source's no-data value. DataError naming the file if it cannot be read or written; nothing is
// left at `out` on failure.
void write_refined_dem(const std::filesystem::path& in, const std::filesystem::path& out,
                       const DetailOptions& options);

}  // namespace littoral::prep
