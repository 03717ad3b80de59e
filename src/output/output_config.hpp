#pragma once
// Which images a frame has and which files it writes (docs/scene-file.md, "[output]"). Plain data.

#include "output/infrared_tone.hpp"
#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace littoral::output {

enum class ImageKind { kRange, kVisual, kMwir, kLwir };

// The names in scene files, plans and sidecars, in enumerator order.
inline constexpr std::array<std::string_view, 4> kImageNames{"range", "visual", "mwir", "lwir"};
inline const char* to_string(ImageKind kind) { return kImageNames[static_cast<std::size_t>(kind)].data(); }

// OpenEXR's lossless compressions (docs/outputs.md, "EXR compression": size and speed measured):
// none, run lengths, zlib per scanline or per 16 scanlines, wavelet (PIZ). The lossy ones (PXR24
// rounds float32 to 24 bits, B44 and DWA are for half floats and pictures) would change the
// ranges and labels the EXR carries, so a scene cannot ask for them.
enum class ExrCompression { kNone, kRle, kZips, kZip, kPiz };
inline constexpr std::array<std::string_view, 5> kExrCompressionNames{"none", "rle", "zips", "zip", "piz"};
inline const char* to_string(ExrCompression c) { return kExrCompressionNames[static_cast<std::size_t>(c)].data(); }

// The PNG previews' zlib level (docs/outputs.md, "PNG compression": level 1 with the Sub filter
// took a fifth to a quarter of level 6's time, for a fifth to a third more bytes; the EXR holds
// the data).
inline constexpr int kDefaultPngCompression = 1;

struct OutputConfig {
  std::vector<ImageKind> images{ImageKind::kRange, ImageKind::kVisual};
  bool exr = true;
  bool png = true;
  bool sidecar = true;
  std::optional<double> range_png_min_m;  // colour scale of the range preview; default: data
  std::optional<double> range_png_max_m;
  InfraredDisplay infrared_display;  // how IR previews turn radiance to grey (infrared_tone.hpp)
  ExrCompression exr_compression = ExrCompression::kZip;
  int png_compression = kDefaultPngCompression;  // 0 (stored) to 9 (smallest)
  // Frames written off the render thread (frame_queue.hpp): writer threads (0: on the render
  // thread) and the frames at most waiting or being written.
  int writer_threads = 1;
  int queue_frames = 2;

  bool wants(ImageKind kind) const {
    for (const ImageKind image : images) {
      if (image == kind) return true;
    }
    return false;
  }
};

}  // namespace littoral::output
