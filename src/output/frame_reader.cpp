#include "output/frame_reader.hpp"

#include "core/error.hpp"
#include "output/frame_writer.hpp"

#include <OpenImageIO/imageio.h>

namespace littoral::output {

LadarFrame read_ladar_exr(const std::filesystem::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) throw InputError(path.string() + ": not a readable EXR (" + OIIO::geterror() + ")");
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.channelindex("ladar.range") < 0) throw InputError(path.string() + ": not a ladar frame (no ladar.range channel)");
  LadarFrame frame;
  frame.width = spec.width;
  frame.height = spec.height;
  const std::size_t pixels = static_cast<std::size_t>(spec.width) * spec.height;
  const auto channels = static_cast<std::size_t>(spec.nchannels);
  std::vector<float> all(pixels * channels);
  if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data())) {
    throw InputError(path.string() + ": cannot read its pixels (" + input->geterror() + ")");
  }
  ladar::LadarImages& images = frame.images;
  if (spec.channelindex("ladar.first") >= 0) images.first_m.resize(pixels);  // with returns
  // The channels the writer writes for these images, filled by name (the vectors are ours).
  for (const LadarChannel& channel : ladar_channels(images)) {
    const int index = spec.channelindex(channel.name);
    if (index < 0) {
      throw InputError(path.string() + ": no channel " + channel.name + " (written by an older littoral?)");
    }
    auto& target = const_cast<std::vector<float>&>(*channel.image);
    target.resize(pixels);
    for (std::size_t p = 0; p < pixels; ++p) target[p] = all[p * channels + static_cast<std::size_t>(index)];
  }
  images.chosen.intensity = images.intensity;  // the chosen return's measured intensity
  return frame;
}

}  // namespace littoral::output
