#include "lcc/region_texture.hpp"

#include "core/check.hpp"
#include "core/counter_rng.hpp"
#include "core/error.hpp"
#include "core/image_files.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace littoral::lcc {
namespace {

constexpr std::uint64_t kGradientStream = 0x5e610;

int wrap(int i, int period) { return ((i % period) + period) % period; }

double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// The gradient's angle at lattice node (ix, iy), both already wrapped into the period.
double gradient_angle(int ix, int iy, int period, std::uint64_t seed) {
  const RandomKey key{seed, kGradientStream, static_cast<std::uint64_t>(ix), static_cast<std::uint64_t>(iy),
                      static_cast<std::uint64_t>(period)};
  return 2.0 * std::numbers::pi * random_uniform(key);
}

// Perlin's blend of the four corners' ramps; corner(ix, iy, dx, dy) is the ramp of node
// (ix, iy) (unwrapped) at offset (dx, dy) from it.
template <typename Corner>
double gradient_noise(double x, double y, const Corner& corner) {
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
  const double dx = x - ix, dy = y - iy;
  const double u = fade(dx), v = fade(dy);
  const double bottom = (1 - u) * corner(ix, iy, dx, dy) + u * corner(ix + 1, iy, dx - 1, dy);
  const double top = (1 - u) * corner(ix, iy + 1, dx, dy - 1) + u * corner(ix + 1, iy + 1, dx - 1, dy - 1);
  return std::numbers::sqrt2 * ((1 - v) * bottom + v * top);
}

// Zero mean, largest magnitude 1 (a constant field stays zero).
void normalise(std::vector<double>& field) {
  double mean = 0.0;
  for (const double v : field) mean += v;
  mean /= static_cast<double>(field.size());
  double largest = 0.0;
  for (double& v : field) largest = std::max(largest, std::abs(v -= mean));
  if (largest > 0.0) {
    for (double& v : field) v /= largest;
  }
}

// fBm of periodic gradient noise sampled at texel centres: octaves double the lattice until its
// cells are two texels; every lattice period divides the tile, so the tile wraps.
std::vector<double> fbm(int size, int base_period, std::uint64_t seed) {
  std::vector<double> field(static_cast<std::size_t>(size) * static_cast<std::size_t>(size), 0.0);
  double amplitude = 1.0;
  for (int period = base_period, octave = 0; period <= size / 2 && octave < 6; period *= 2, ++octave) {
    const PeriodicNoise noise(period, seed + static_cast<std::uint64_t>(octave));
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const double u = (x + 0.5) / size * period, v = (y + 0.5) / size * period;
        field[static_cast<std::size_t>(y * size + x)] += amplitude * noise(u, v);
      }
    }
    amplitude *= 0.5;
  }
  normalise(field);
  return field;
}

double srgb_decode(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

struct Picture {
  int width = 0, height = 0;
  std::vector<float> rgb;  // linear
  float at(double x, double y, int c) const;  // periodic bilinear
};

float Picture::at(double x, double y, int c) const {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  const auto texel = [&](int i, int j) {
    return rgb[3 * (static_cast<std::size_t>(wrap(j, height)) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(wrap(i, width))) + static_cast<std::size_t>(c)];
  };
  return static_cast<float>((1 - fy) * ((1 - fx) * texel(x0, y0) + fx * texel(x0 + 1, y0)) +
                            fy * ((1 - fx) * texel(x0, y0 + 1) + fx * texel(x0 + 1, y0 + 1)));
}

Picture read_picture(const std::filesystem::path& path) {
  const image_files::ReadImage image = image_files::codec().read(path.string());
  if (!image.opened) throw DataError(path, "cannot read the region image: " + image.error);
  if (image.channels < 1 || image.width < 8 || image.height < 8) {
    throw DataError(path, "a region image needs at least 8 x 8 pixels and one channel, found " +
                              std::to_string(image.width) + " x " + std::to_string(image.height));
  }
  if (!image.read) throw DataError(path, "cannot read the region image's pixels: " + image.error);
  const std::vector<float>& raw = image.pixels;
  const bool encoded = image.integer_encoded;
  Picture picture{image.width, image.height, {}};
  picture.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  for (std::size_t p = 0; p < picture.rgb.size() / 3; ++p) {
    for (int c = 0; c < 3; ++c) {
      const double v = raw[p * static_cast<std::size_t>(image.channels) +
                           static_cast<std::size_t>(std::min(c, image.channels - 1))];
      picture.rgb[3 * p + static_cast<std::size_t>(c)] =
          static_cast<float>(encoded ? srgb_decode(std::clamp(v, 0.0, 1.0)) : std::max(v, 0.0));
    }
  }
  return picture;
}

double luminance(float r, float g, float b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }

}  // namespace

double periodic_noise(double x, double y, int period, std::uint64_t seed) {
  LITTORAL_CHECK(period >= 1, "a positive period");
  return gradient_noise(x, y, [&](int ix, int iy, double dx, double dy) {
    const double angle = gradient_angle(wrap(ix, period), wrap(iy, period), period, seed);
    return std::cos(angle) * dx + std::sin(angle) * dy;
  });
}

PeriodicNoise::PeriodicNoise(int period, std::uint64_t seed) : period_(period) {
  LITTORAL_CHECK(period >= 1, "a positive period");
  const auto nodes = static_cast<std::size_t>(period) * static_cast<std::size_t>(period);
  cos_.resize(nodes);
  sin_.resize(nodes);
  for (int iy = 0; iy < period; ++iy) {
    for (int ix = 0; ix < period; ++ix) {
      const double angle = gradient_angle(ix, iy, period, seed);
      const std::size_t node = static_cast<std::size_t>(iy * period + ix);
      cos_[node] = std::cos(angle);
      sin_[node] = std::sin(angle);
    }
  }
}

double PeriodicNoise::operator()(double x, double y) const {
  return gradient_noise(x, y, [&](int ix, int iy, double dx, double dy) {
    const auto node = static_cast<std::size_t>(wrap(iy, period_) * period_ + wrap(ix, period_));
    return cos_[node] * dx + sin_[node] * dy;
  });
}

RegionImage synthesize_region(const MaterialProperties& material, const RegionOptions& options) {
  const int size = options.size;
  const int base = std::max(1, static_cast<int>(std::lround(options.tile_m / material.texture_feature_m)));
  const std::uint64_t seed = options.seed * 1000 + static_cast<std::uint64_t>(material.material) * 16;
  const std::vector<double> v = fbm(size, std::min(base, size / 2), seed);
  const std::vector<double> hue = fbm(size, std::min(2 * base, size / 2), seed + 8);
  const double c = material.texture_contrast;
  RegionImage region{size, std::vector<float>(v.size() * 4)};
  const std::array<double, 3> tint{0.5, -0.25, -0.75};  // greener/redder patches, zero sum
  for (std::size_t p = 0; p < v.size(); ++p) {
    for (std::size_t k = 0; k < 3; ++k) {
      region.rgba[4 * p + k] = static_cast<float>(1.0 + c * (0.85 * v[p] + 0.15 * tint[k] * hue[p]));
    }
    region.rgba[4 * p + 3] = static_cast<float>(v[p]);
  }
  return region;
}

double seam_ratio(int width, int height, const std::vector<float>& lum) {
  const auto at = [&](int x, int y) { return lum[static_cast<std::size_t>(y * width + x)]; };
  double inside = 0.0, seam = 0.0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x + 1 < width; ++x) inside += std::abs(at(x + 1, y) - at(x, y));
    seam += std::abs(at(0, y) - at(width - 1, y));
  }
  for (int x = 0; x < width; ++x) {
    for (int y = 0; y + 1 < height; ++y) inside += std::abs(at(x, y + 1) - at(x, y));
    seam += std::abs(at(x, 0) - at(x, height - 1));
  }
  inside /= static_cast<double>(height * (width - 1) + width * (height - 1));
  seam /= static_cast<double>(width + height);
  if (inside <= 0.0) return seam > 0.0 ? HUGE_VAL : 1.0;
  return seam / inside;
}

RegionImage region_from_image(const std::filesystem::path& path, const RegionOptions& options) {
  const Picture picture = read_picture(path);
  std::vector<float> lum(static_cast<std::size_t>(picture.width) * picture.height);
  for (std::size_t p = 0; p < lum.size(); ++p) {
    lum[p] = static_cast<float>(luminance(picture.rgb[3 * p], picture.rgb[3 * p + 1], picture.rgb[3 * p + 2]));
  }
  const double ratio = seam_ratio(picture.width, picture.height, lum);
  if (ratio > kMaxSeamRatio) {
    throw DataError(path, "the region image does not wrap seamlessly: the jump across its edges is " +
                              std::to_string(ratio) + " times that between neighbouring pixels (at most " +
                              std::to_string(kMaxSeamRatio) + " expected); make it tileable first");
  }
  // Periodic supersampled resampling to size x size.
  const int size = options.size;
  const int k = std::max(1, static_cast<int>(std::ceil(std::max(picture.width, picture.height) /
                                                       static_cast<double>(size))));
  std::vector<double> rgb(static_cast<std::size_t>(size) * size * 3, 0.0);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      for (int sy = 0; sy < k; ++sy) {
        for (int sx = 0; sx < k; ++sx) {
          const double px = (x + (sx + 0.5) / k) * picture.width / size - 0.5;
          const double py = (y + (sy + 0.5) / k) * picture.height / size - 0.5;
          for (int c = 0; c < 3; ++c) {
            rgb[3 * static_cast<std::size_t>(y * size + x) + static_cast<std::size_t>(c)] +=
                picture.at(px, py, c) / static_cast<double>(k * k);
          }
        }
      }
    }
  }
  std::array<double, 3> mean{};
  for (std::size_t p = 0; p < rgb.size(); ++p) mean[p % 3] += rgb[p];
  for (double& m : mean) m = std::max(m / static_cast<double>(size * size), 1e-12);
  std::vector<double> v(static_cast<std::size_t>(size) * size);
  for (std::size_t p = 0; p < v.size(); ++p) {
    v[p] = luminance(static_cast<float>(rgb[3 * p] / mean[0]), static_cast<float>(rgb[3 * p + 1] / mean[1]),
                     static_cast<float>(rgb[3 * p + 2] / mean[2]));
  }
  normalise(v);
  RegionImage region{size, std::vector<float>(v.size() * 4)};
  for (std::size_t p = 0; p < v.size(); ++p) {
    for (std::size_t c = 0; c < 3; ++c) region.rgba[4 * p + c] = static_cast<float>(rgb[3 * p + c] / mean[c]);
    region.rgba[4 * p + 3] = static_cast<float>(v[p]);
  }
  return region;
}

std::vector<RegionImage> build_regions(const MaterialTable& table, const RegionOptions& options,
                                       const std::map<Material, std::filesystem::path>& images) {
  LITTORAL_CHECK(options.size >= 8 && options.size <= 1024 && (options.size & (options.size - 1)) == 0,
                 "a power-of-two region size in [8, 1024]");
  std::vector<RegionImage> regions;
  std::vector<const MaterialProperties*> synthesized;
  for (const MaterialProperties& m : table.all()) {  // user images in table order (their errors too)
    const auto code = static_cast<std::size_t>(m.material);
    if (code >= static_cast<std::size_t>(kFirstExtraMaterial)) continue;  // no land cover draws it
    if (regions.size() <= code) regions.resize(code + 1);
    const auto image = images.find(m.material);
    if (image == images.end()) {
      synthesized.push_back(&m);
    } else {
      regions[code] = region_from_image(image->second, options);
    }
  }
  parallel_for(synthesized.size(), [&](std::size_t k) {  // each class's on its own, on every core
    regions[static_cast<std::size_t>(synthesized[k]->material)] = synthesize_region(*synthesized[k], options);
  });
  return regions;
}

}  // namespace littoral::lcc
