#include "output/display_image.hpp"

#include "core/check.hpp"
#include "core/error.hpp"
#include "core/image_files.hpp"
#include "core/log.hpp"
#include "output/colormap.hpp"
#include "output/output_config.hpp"
#include "output/range_statistics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace littoral::output {
namespace {

constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// The colour of source pixel p, in display (sRGB-encoded) values.
std::array<float, 3> colour(const FrameImages& images, DisplayKind kind, std::size_t p,
                            double lo, double hi, const InfraredTone* tone) {
  const std::array<float, 3> black{0.0f, 0.0f, 0.0f};
  switch (kind) {
    case DisplayKind::kVisual: {
      const float* v = &images.visual_rgb[3 * p];
      return {srgb_encode(v[0]), srgb_encode(v[1]), srgb_encode(v[2])};
    }
    case DisplayKind::kRange:
    case DisplayKind::kLadarRange: {
      const float r = kind == DisplayKind::kRange ? images.range_m[p] : images.ladar.range_m[p];
      return std::isnan(r) ? black : jet((r - lo) / std::max(hi - lo, 1e-6));
    }
    case DisplayKind::kMwir:
    case DisplayKind::kLwir: {
      const float v = kind == DisplayKind::kMwir ? images.mwir[p] : images.lwir[p];
      const float g = static_cast<float>(tone->grey(v));
      return {g, g, g};
    }
    case DisplayKind::kLadarIntensity: {
      const float v = images.ladar.intensity[p];
      const float g = v > 0.0f ? static_cast<float>(std::clamp(
                                     (std::log10(v) - lo) / std::max(hi - lo, 1e-9), 0.0, 1.0))
                               : 0.0f;
      return {g, g, g};
    }
  }
  return black;
}

std::pair<double, double> scale_of(const FrameImages& images, DisplayKind kind) {
  if (kind == DisplayKind::kLadarIntensity) return intensity_scale(images.ladar.intensity);
  if (kind == DisplayKind::kVisual) return {0.0, 1.0};
  if (kind == DisplayKind::kMwir || kind == DisplayKind::kLwir) return {0.0, 1.0};  // a tone curve
  const RangeStatistics s = range_statistics(kind == DisplayKind::kRange
                                                 ? std::span<const float>(images.range_m)
                                                 : std::span<const float>(images.ladar.range_m));
  return {s.min_m, s.max_m > s.min_m ? s.max_m : s.min_m + 1.0};
}

}  // namespace

std::pair<double, double> intensity_scale(std::span<const float> intensity) {
  std::vector<float> positive;
  for (const float value : intensity) {
    if (value > 0.0f) positive.push_back(value);
  }
  if (positive.empty()) return {0.0, 1.0};
  std::sort(positive.begin(), positive.end());
  const double lo = positive[positive.size() / 100];
  double hi = positive[std::min(positive.size() - 1, positive.size() * 995 / 1000)];
  if (hi <= lo) hi = lo * 10.0;
  return {std::log10(lo), std::log10(hi)};
}

bool can_display(const FrameImages& images, DisplayKind kind) {
  switch (kind) {
    case DisplayKind::kVisual: return images.has_visual();
    case DisplayKind::kRange: return images.has_range();
    case DisplayKind::kLadarRange:
    case DisplayKind::kLadarIntensity: return images.has_ladar();
    case DisplayKind::kMwir: return images.has_mwir();
    case DisplayKind::kLwir: return images.has_lwir();
  }
  return false;
}

Rgb8Image display_image(const FrameImages& images, DisplayKind kind, int width, int height,
                        const std::vector<std::string>& hud_lines, const InfraredDisplay& infrared) {
  LITTORAL_CHECK(can_display(images, kind), "the image to display");
  LITTORAL_CHECK(width > 0 && height > 0, "a display size");
  const auto [lo, hi] = scale_of(images, kind);
  std::optional<InfraredTone> tone;
  if (kind == DisplayKind::kMwir) tone = InfraredTone::make(images.mwir, radiometry::mwir_band(), infrared);
  if (kind == DisplayKind::kLwir) tone = InfraredTone::make(images.lwir, radiometry::lwir_band(), infrared);
  const InfraredTone* curve = tone ? &*tone : nullptr;
  std::vector<float> canvas(static_cast<std::size_t>(width) * height * 3, 0.0f);
  for (int y = 0; y < height; ++y) {
    const int sy = std::min(images.height - 1, y * images.height / height);
    for (int x = 0; x < width; ++x) {
      const int sx = std::min(images.width - 1, x * images.width / width);
      const auto c = colour(images, kind, static_cast<std::size_t>(sy) * images.width + sx, lo, hi, curve);
      std::copy(c.begin(), c.end(), &canvas[3 * (static_cast<std::size_t>(y) * width + x)]);
    }
  }
  if (curve && width >= 2 * kInfraredLegendWidth) {
    draw_infrared_legend(canvas, width, height, 3, width - kInfraredLegendWidth, *curve);
  }
  const int font_px = std::clamp(height / 30, 10, 18);
  const float white[3] = {1.0f, 1.0f, 1.0f};
  const image_files::ImageCodec& codec = image_files::codec();
  for (std::size_t i = 0; i < hud_lines.size(); ++i) {
    const int baseline = static_cast<int>(i + 1) * (font_px + 4);
    std::string error;
    if (!codec.render_text(canvas.data(), width, height, 3, 6, baseline, hud_lines[i], font_px, kFont, white, error)) {
      log::warn("HUD text left out: {}", error);
      break;
    }
  }
  Rgb8Image out{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3)};
  codec.to_8bit(canvas.data(), width, height, 3, out.rgb.data());
  return out;
}

void write_png(const std::filesystem::path& path, const Rgb8Image& image) {
  std::string error;
  if (!image_files::codec().write_8bit(path.string(), image.width, image.height, 3,
                                       image.rgb.data(), kDefaultPngCompression, error)) {
    throw RuntimeFailure("cannot write " + path.string() + ": " + error);
  }
}

}  // namespace littoral::output
