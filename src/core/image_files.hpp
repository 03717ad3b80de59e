#pragma once
// Image files (EXR, PNG, and whatever else OpenImageIO reads) through a module loaded when the
// first image is read or written. Debian's OpenImageIO brings 260 shared libraries that cost
// every process 0.3 s and 95 MiB at start (docs/bench/README.md, "Start-up"); commands that
// touch no image (`plan`, `--version`, `prep`) no longer pay for them. The module,
// liblittoral_image_files.so, is looked for where the build put it, then beside the executable;
// LITTORAL_IMAGE_MODULE names another.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace littoral::image_files {

// An image as read: every channel as float, interleaved; `opened` false when the file could not
// be opened (nothing else is set), `read` false when its pixels could not be read (its header is).
struct ReadImage {
  bool opened = false;
  bool read = false;
  std::string error;
  int width = 0, height = 0, channels = 0;
  std::vector<std::string> channel_names;
  bool integer_encoded = false;  // stored as 8- or 16-bit integers (sRGB pictures)
  std::vector<float> pixels;
};

// A float EXR to write: interleaved pixels, the channels' names, string attributes
// (compression, ImageDescription, ...).
struct ExrImage {
  int width = 0, height = 0;
  std::vector<std::string> channel_names;
  std::vector<std::pair<std::string, std::string>> attributes;
  const float* pixels = nullptr;
};

// What the module does; every call returns false with `error` set when it fails.
class ImageCodec {
 public:
  virtual ~ImageCodec() = default;
  virtual ReadImage read(const std::string& path) const = 0;
  virtual bool write_exr(const std::string& path, const ExrImage& image, std::string& error) const = 0;
  // Writes 8 bits a channel in the format the file name asks for (PNG); float pixels are
  // clamped to [0, 1] and rounded as OpenImageIO converts them. A PNG's rows are filtered by
  // their left neighbour (PNG's Sub filter) and deflated at zlib level `png_compression`
  // (0: stored, 9: smallest; docs/outputs.md, "PNG compression").
  virtual bool write_8bit(const std::string& path, int width, int height, int channels,
                          const float* pixels, int png_compression, std::string& error) const = 0;
  virtual bool write_8bit(const std::string& path, int width, int height, int channels,
                          const std::uint8_t* pixels, int png_compression,
                          std::string& error) const = 0;
  // Draws `text` into interleaved float pixels, its baseline starting at (x, y).
  virtual bool render_text(float* pixels, int width, int height, int channels, int x, int y,
                           const std::string& text, int font_px, const std::string& font,
                           const float* colour, std::string& error) const = 0;
  // Float pixels to 8 bits as write_8bit converts them.
  virtual void to_8bit(const float* pixels, int width, int height, int channels, std::uint8_t* out) const = 0;
  virtual std::string library_version() const = 0;
};

// The module's codec, loaded on the first call; throws RuntimeFailure naming every place looked
// in when the module cannot be loaded.
const ImageCodec& codec();
// Loads the module on a thread of its own, for a command that will write images to start
// without waiting for it (a load that fails is reported by the first codec() call).
void load_in_background();
// The codec of the first of `paths` that loads (what codec() does once, with its own places).
const ImageCodec& load_codec(const std::vector<std::string>& paths);

// The module's entry point (extern "C" in the module).
using CodecEntry = const ImageCodec* (*)();
inline constexpr const char* kCodecEntry = "littoral_image_codec";

}  // namespace littoral::image_files
