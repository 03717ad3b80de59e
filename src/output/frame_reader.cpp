#include "output/frame_reader.hpp"

#include "core/error.hpp"
#include "core/image_files.hpp"
#include "output/frame_writer.hpp"

#include <algorithm>

namespace littoral::output {

LadarFrame read_ladar_exr(const std::filesystem::path& path) {
  const image_files::ReadImage exr = image_files::codec().read(path.string());
  if (!exr.opened) throw InputError(path.string() + ": not a readable EXR (" + exr.error + ")");
  const auto channel_index = [&](const std::string& name) {
    const auto found = std::find(exr.channel_names.begin(), exr.channel_names.end(), name);
    return found == exr.channel_names.end() ? -1 : static_cast<int>(found - exr.channel_names.begin());
  };
  if (channel_index("ladar.range") < 0) throw InputError(path.string() + ": not a ladar frame (no ladar.range channel)");
  LadarFrame frame;
  frame.width = exr.width;
  frame.height = exr.height;
  const std::size_t pixels = static_cast<std::size_t>(exr.width) * exr.height;
  const auto channels = static_cast<std::size_t>(exr.channels);
  if (!exr.read) throw InputError(path.string() + ": cannot read its pixels (" + exr.error + ")");
  const std::vector<float>& all = exr.pixels;
  ladar::LadarImages& images = frame.images;
  if (channel_index("ladar.first") >= 0) images.first_m.resize(pixels);  // with returns
  // The channels the writer writes for these images, filled by name (the vectors are ours).
  for (const LadarChannel& channel : ladar_channels(images)) {
    const int index = channel_index(channel.name);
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
