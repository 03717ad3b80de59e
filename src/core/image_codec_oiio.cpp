// The image module (core/image_files.hpp): littoral's image reads and writes through
// OpenImageIO, built as liblittoral_image_files.so and loaded on first use.

#include "core/image_files.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <vector>

namespace littoral::image_files {
namespace {

namespace OIIO = OIIO_NAMESPACE;

class OiioCodec final : public ImageCodec {
 public:
  ReadImage read(const std::string& path) const override {
    ReadImage image;
    auto input = OIIO::ImageInput::open(path);
    if (!input) {
      image.error = OIIO::geterror();
      return image;
    }
    image.opened = true;
    const OIIO::ImageSpec& spec = input->spec();
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    image.channel_names = spec.channelnames;
    image.integer_encoded = spec.format.basetype == OIIO::TypeDesc::UINT8 ||
                            spec.format.basetype == OIIO::TypeDesc::UINT16;
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1) {
      image.error = "no pixels";
      return image;
    }
    image.pixels.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    image.read = input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
    if (!image.read) {
      image.error = input->geterror();
      image.pixels.clear();
    }
    return image;
  }

  bool write_exr(const std::string& path, const ExrImage& image, std::string& error) const override {
    OIIO::ImageSpec spec(image.width, image.height, static_cast<int>(image.channel_names.size()),
                         OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.channel_names;
    spec.alpha_channel = -1;
    for (const auto& [name, value] : image.attributes) spec.attribute(name, value);
    auto writer = OIIO::ImageOutput::create(path);
    if (!writer || !writer->open(path, spec) || !writer->write_image(OIIO::TypeDesc::FLOAT, image.pixels) ||
        !writer->close()) {
      error = writer ? writer->geterror() : OIIO::geterror();
      return false;
    }
    return true;
  }

  bool write_8bit(const std::string& path, int width, int height, int channels, const float* pixels,
                  int png_compression, std::string& error) const override {
    std::vector<std::uint8_t> encoded(static_cast<std::size_t>(width) * height * channels);
    to_8bit(pixels, width, height, channels, encoded.data());
    return write_8bit(path, width, height, channels, encoded.data(), png_compression, error);
  }

  // Through ImageOutput rather than ImageBuf::write, which took 3 to 3.5 ms more an image for
  // the same bytes (a 432 x 240 preview: 5.9 against 2.4 ms).
  bool write_8bit(const std::string& path, int width, int height, int channels,
                  const std::uint8_t* pixels, int png_compression,
                  std::string& error) const override {
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", png_compression);
    spec.attribute("png:filter", kPngFilterSub);
    auto writer = OIIO::ImageOutput::create(path);
    if (!writer || !writer->open(path, spec) ||
        !writer->write_image(OIIO::TypeDesc::UINT8, pixels) || !writer->close()) {
      error = writer ? writer->geterror() : OIIO::geterror();
      return false;
    }
    return true;
  }

  bool render_text(float* pixels, int width, int height, int channels, int x, int y, const std::string& text,
                   int font_px, const std::string& font, const float* colour, std::string& error) const override {
    OIIO::ImageBuf buffer(OIIO::ImageSpec(width, height, channels, OIIO::TypeDesc::FLOAT), pixels);
    if (OIIO::ImageBufAlgo::render_text(buffer, x, y, text, font_px, font,
                                        OIIO::cspan<float>(colour, channels))) {
      return true;
    }
    error = buffer.geterror();
    return false;
  }

  void to_8bit(const float* pixels, int width, int height, int channels, std::uint8_t* out) const override {
    const OIIO::ImageBuf buffer(OIIO::ImageSpec(width, height, channels, OIIO::TypeDesc::FLOAT),
                                const_cast<float*>(pixels));
    buffer.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, channels), OIIO::TypeDesc::UINT8, out);
  }

  std::string library_version() const override { return OIIO_VERSION_STRING; }

 private:
  // libpng's PNG_FILTER_SUB: on the previews within 4 % of the size its adaptive choice gives,
  // in 52-59 % of its time (docs/outputs.md, "PNG compression").
  static constexpr int kPngFilterSub = 0x10;
};

}  // namespace
}  // namespace littoral::image_files

extern "C" __attribute__((visibility("default"))) const littoral::image_files::ImageCodec* littoral_image_codec() {
  static const littoral::image_files::OiioCodec codec;
  return &codec;
}
