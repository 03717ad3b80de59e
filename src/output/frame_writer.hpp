#pragma once
// Writes one sensor frame through OpenImageIO: a float32 OpenEXR with every image as channels
// ("R", "G", "B" linear visual radiance; "range" in metres, NaN where nothing is seen; for a
// ladar the layer "ladar": range, intensity, passive, valid, the return count and the chosen
// return's labels and, with subsamples, the first, strongest and last returns with theirs;
// docs/outputs.md), PNG previews (colour-coded range with a legend bar; sRGB visual; ladar
// range and log intensity) and the JSON sidecar. A frame's
// files are written all or nothing (atomic_files.hpp).

#include "output/output_config.hpp"
#include "output/atomic_files.hpp"
#include "output/frame_images.hpp"
#include "output/range_statistics.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace littoral::output {

// The ladar's EXR channels in channel order, with the unit and the no-value convention the
// sidecar states for each.
struct LadarChannel {
  std::string name;
  const std::vector<float>* image;
  const char* unit;
  const char* missing;
};
std::vector<LadarChannel> ladar_channels(const ladar::LadarImages& ladar);

void write_exr(const std::filesystem::path& path, const FrameImages& images,
               const std::string& description, ExrCompression compression = ExrCompression::kZip);

// The previews below are deflated at zlib level `png_compression` (OutputConfig::png_compression).

// Colour-coded range from min_m (blue) to max_m (red), black where there is no return, with a
// legend bar labelled in metres to the right of the image.
void write_range_png(const std::filesystem::path& path, const FrameImages& images, double min_m,
                     double max_m, int png_compression = kDefaultPngCompression);
void write_range_png(const std::filesystem::path& path, int width, int height,
                     std::span<const float> range_m, double min_m, double max_m,
                     int png_compression = kDefaultPngCompression);

// Grey, logarithmic in the intensity between its 1st and 99.5th percentiles over the pixels
// with a positive value; zero or negative (noise) is black.
void write_intensity_png(const std::filesystem::path& path, int width, int height,
                         std::span<const float> intensity,
                         int png_compression = kDefaultPngCompression);

// Grey through the frame's tone curve for `band` (infrared_tone.hpp), with a legend bar in
// radiance and apparent temperature to the right of the image (an IR image).
void write_radiance_png(const std::filesystem::path& path, const FrameImages& images,
                        std::span<const float> radiance, const radiometry::SpectralBand& band,
                        const InfraredDisplay& display = {},
                        int png_compression = kDefaultPngCompression);

void write_visual_png(const std::filesystem::path& path, const FrameImages& images,
                      int png_compression = kDefaultPngCompression);

void write_json(const std::filesystem::path& path, const nlohmann::json& document);

// The colour scale of a range preview: the scene's limits where given, else the frame's range.
std::pair<double, double> range_preview_scale(const OutputConfig& output,
                                              const RangeStatistics& statistics);

// Writes the images that `output` asks for (EXR, PNG previews) into `directory` (which must
// exist) under temporary names staged in `files`, and returns their final paths;
// files.commit() puts them in place.
std::vector<std::filesystem::path> write_frame(AtomicFileSet& files,
                                               const std::filesystem::path& directory,
                                               const std::string& sensor, int frame,
                                               const FrameImages& images,
                                               const OutputConfig& output);

// Stages the sidecar last, once the sensor's other files of the frame (`written`, already staged
// in `files`) are written: it lists them with their sizes under "files", so that a frame can be
// checked complete later (frame_check.hpp), and as it is renamed after them, a sidecar in place
// means its files are too. Returns its final path.
std::filesystem::path write_sidecar(AtomicFileSet& files, const std::filesystem::path& directory,
                                    const std::string& sensor, int frame, nlohmann::json sidecar,
                                    const std::vector<std::filesystem::path>& written);

}  // namespace littoral::output
