#pragma once
// Which images a frame has and which files it writes (docs/scene-file.md, "[output]"). Plain data.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace littoral::output {

enum class ImageKind { kRange, kVisual, kMwir, kLwir };

// The names in scene files, plans and sidecars, in enumerator order.
inline constexpr std::array<std::string_view, 4> kImageNames{"range", "visual", "mwir", "lwir"};
inline const char* to_string(ImageKind kind) { return kImageNames[static_cast<std::size_t>(kind)].data(); }

struct OutputConfig {
  std::vector<ImageKind> images{ImageKind::kRange, ImageKind::kVisual};
  bool exr = true;
  bool png = true;
  bool sidecar = true;
  std::optional<double> range_png_min_m;  // colour scale of the range preview; default: data
  std::optional<double> range_png_max_m;

  bool wants(ImageKind kind) const {
    for (const ImageKind image : images) {
      if (image == kind) return true;
    }
    return false;
  }
};

}  // namespace littoral::output
