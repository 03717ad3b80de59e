#include "output/frame_writer.hpp"

#include "core/check.hpp"
#include "core/error.hpp"
#include "core/image_files.hpp"
#include "core/log.hpp"
#include "output/file_names.hpp"
#include "output/colormap.hpp"
#include "output/display_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <span>

namespace littoral::output {
namespace {

constexpr const char* kLegendFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// A float image filled in place and written as 8-bit (the PNG's zlib remains the cost).
class Canvas {
 public:
  Canvas(int width, int height, int channels)
      : width_(width), height_(height), channels_(channels),
        pixels_(static_cast<std::size_t>(width) * height * channels, 0.0f) {}
  float* at(int x, int y) {
    return &pixels_[(static_cast<std::size_t>(y) * width_ + x) * static_cast<std::size_t>(channels_)];
  }
  void fill(std::span<const float> colour) {
    for (std::size_t p = 0; p < pixels_.size(); p += colour.size()) std::copy(colour.begin(), colour.end(), &pixels_[p]);
  }
  // Draws `text` with its baseline from (x, y); false with `error` set when it cannot.
  bool text(int x, int y, const std::string& text, int font_px, const float* colour, std::string& error) {
    return image_files::codec().render_text(pixels_.data(), width_, height_, channels_, x, y, text, font_px,
                                            kLegendFont, colour, error);
  }
  void save(const std::filesystem::path& path, int png_compression) const {
    std::string error;
    if (!image_files::codec().write_8bit(path.string(), width_, height_, channels_, pixels_.data(),
                                         png_compression, error)) {
      throw RuntimeFailure("cannot write " + path.string() + ": " + error);
    }
  }

 private:
  int width_, height_, channels_;
  std::vector<float> pixels_;
};

std::string metres_label(double value) {
  char text[32];
  std::snprintf(text, sizeof text, value >= 100.0 ? "%.0f m" : "%.1f m", value);
  return text;
}

// Bar from max (top) to min (bottom) with five labels, drawn into the columns right of `width`.
void draw_legend(Canvas& canvas, int width, int height, double min_m, double max_m) {
  const int bar_x0 = width + 8, bar_x1 = width + 24;
  const int top = std::min(12, height / 8), bottom = height - 1 - top;
  for (int y = top; y <= bottom; ++y) {
    const double t = bottom == top ? 0.0 : static_cast<double>(bottom - y) / (bottom - top);
    const auto colour = jet(t);
    for (int x = bar_x0; x < bar_x1; ++x) std::copy(colour.begin(), colour.end(), canvas.at(x, y));
  }
  const int font_px = std::clamp(height / 24, 9, 16);
  if (height < 4 * font_px) return;  // too small for readable labels
  const float white[3] = {1.0f, 1.0f, 1.0f};
  constexpr int kLabels = 5;
  for (int i = 0; i < kLabels; ++i) {
    const double t = static_cast<double>(i) / (kLabels - 1);
    const int y = bottom - static_cast<int>(std::lround(t * (bottom - top)));
    const std::string label = metres_label(min_m + t * (max_m - min_m));
    std::string error;
    if (!canvas.text(bar_x1 + 4, y + font_px / 2, label, font_px, white, error)) {
      log::warn("range legend labels left out: {}", error);
      return;
    }
  }
}

// Every single-channel image of the frame with its EXR channel name, in channel order.
std::vector<std::pair<std::string, const std::vector<float>*>> scalar_channels(
    const FrameImages& images) {
  std::vector<std::pair<std::string, const std::vector<float>*>> channels;
  if (images.has_range()) channels.emplace_back("range", &images.range_m);
  if (images.has_mwir()) channels.emplace_back("mwir", &images.mwir);
  if (images.has_lwir()) channels.emplace_back("lwir", &images.lwir);
  if (images.has_ladar()) {
    for (const LadarChannel& channel : ladar_channels(images.ladar)) {
      channels.emplace_back(channel.name, channel.image);
    }
  }
  return channels;
}

}  // namespace

std::vector<LadarChannel> ladar_channels(const ladar::LadarImages& ladar) {
  constexpr const char* kNone = "NaN where the detector has no such return";
  std::vector<LadarChannel> channels{
      {"ladar.range", &ladar.range_m, "m, measured (with noise)", "NaN: no detection"},
      {"ladar.intensity", &ladar.intensity, "W/m^2 at the aperture, measured", ""},
      {"ladar.passive", &ladar.passive, "W/m^2 at the aperture, noise-free", ""},
      {"ladar.valid", &ladar.valid, "1: detected, 0: not", ""},
      {"ladar.returns", &ladar.returns, "detected returns of the detector", ""}};
  const auto echo = [&](const std::string& prefix, const ladar::EchoImages& e, bool with_range,
                        const std::vector<float>* range) {
    if (with_range) channels.push_back({prefix, range, "m, measured (with noise)", kNone});
    channels.push_back({prefix + ".ideal_range", &e.ideal_range_m, "m, noise-free range of the return's surface", kNone});
    if (with_range) channels.push_back({prefix + ".intensity", &e.intensity, "W/m^2 at the aperture, measured", kNone});
    channels.push_back({prefix + ".number", &e.number, "return number, 1 = nearest detected", kNone});
    channels.push_back({prefix + ".material", &e.material, "material code of the dominant sample", kNone});
    channels.push_back({prefix + ".incidence", &e.incidence_deg, "deg between the ray and the surface normal", kNone});
  };
  echo("ladar", ladar.chosen, false, nullptr);
  if (ladar.has_returns()) {
    echo("ladar.first", ladar.first, true, &ladar.first_m);
    echo("ladar.strongest", ladar.strongest, true, &ladar.strongest_m);
    echo("ladar.last", ladar.last, true, &ladar.last_m);
  }
  return channels;
}

void write_exr(const std::filesystem::path& path, const FrameImages& images,
               const std::string& description, ExrCompression compression) {
  std::vector<std::string> names;
  if (images.has_visual()) names.insert(names.end(), {"R", "G", "B"});
  const auto scalars = scalar_channels(images);
  for (const auto& [name, image] : scalars) names.push_back(name);
  LITTORAL_CHECK(!names.empty(), "a frame with no image");
  const std::size_t channels = names.size(), pixels = images.pixel_count();
  std::vector<float> interleaved(pixels * channels);
  for (std::size_t p = 0; p < pixels; ++p) {
    float* out = &interleaved[p * channels];
    if (images.has_visual()) {
      for (int c = 0; c < 3; ++c) *out++ = images.visual_rgb[p * 3 + static_cast<std::size_t>(c)];
    }
    for (const auto& [name, image] : scalars) *out++ = (*image)[p];
  }
  image_files::ExrImage exr{images.width, images.height, names, {}, interleaved.data()};
  exr.attributes = {{"compression", to_string(compression)}, {"ImageDescription", description},
                    // OpenImageIO stamps the wall-clock time where DateTime is unset: the same frame
                    // must give the same bytes (determinism, shards), so it is the EXIF "unknown"
                    // date (the sidecar has the scene time).
                    {"DateTime", "    :  :     :  :  "},
                    {"littoral:range_units", "m (NaN: no surface)"},
                    {"littoral:visual_units", "linear relative radiance"}};
  if (images.has_ladar()) {
    exr.attributes.emplace_back("littoral:ladar_units",
                                "range m (NaN: no detection); intensity, passive W/m^2 at the aperture; "
                                "valid 0/1");
  }
  std::string error;
  if (!image_files::codec().write_exr(path.string(), exr, error)) {
    throw RuntimeFailure("cannot write " + path.string() + ": " + error);
  }
}

void write_range_png(const std::filesystem::path& path, int width, int height,
                     std::span<const float> range_m, double min_m, double max_m,
                     int png_compression) {
  LITTORAL_CHECK(range_m.size() == static_cast<std::size_t>(width) * height, "a range image");
  constexpr int kLegendWidth = 112;
  Canvas canvas(width + kLegendWidth, height, 3);
  const float background[3] = {0.12f, 0.12f, 0.12f};
  canvas.fill(background);
  const double span = std::max(max_m - min_m, 1e-6);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float range = range_m[static_cast<std::size_t>(y) * width + x];
      const std::array<float, 3> black{0.0f, 0.0f, 0.0f};
      const auto colour = std::isnan(range) ? black : jet((range - min_m) / span);
      std::copy(colour.begin(), colour.end(), canvas.at(x, y));
    }
  }
  draw_legend(canvas, width, height, min_m, max_m);
  canvas.save(path, png_compression);
}

void write_range_png(const std::filesystem::path& path, const FrameImages& images, double min_m,
                     double max_m, int png_compression) {
  LITTORAL_CHECK(images.has_range(), "no range image");
  write_range_png(path, images.width, images.height, images.range_m, min_m, max_m, png_compression);
}

void write_intensity_png(const std::filesystem::path& path, int width, int height,
                         std::span<const float> intensity, int png_compression) {
  LITTORAL_CHECK(intensity.size() == static_cast<std::size_t>(width) * height,
                 "an intensity image");
  const auto [log_lo, log_hi] = intensity_scale(intensity);
  const double log_span = log_hi - log_lo;
  Canvas canvas(width, height, 1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float value = intensity[static_cast<std::size_t>(y) * width + x];
      const float grey = value > 0.0f ? static_cast<float>(std::clamp(
                                            (std::log10(value) - log_lo) / log_span, 0.0, 1.0))
                                      : 0.0f;
      *canvas.at(x, y) = grey;
    }
  }
  canvas.save(path, png_compression);
}

void write_radiance_png(const std::filesystem::path& path, const FrameImages& images,
                        std::span<const float> radiance, const radiometry::SpectralBand& band,
                        const InfraredDisplay& display, int png_compression) {
  LITTORAL_CHECK(radiance.size() == static_cast<std::size_t>(images.width) * images.height,
                 "a radiance image");
  const InfraredTone tone = InfraredTone::make(radiance, band, display);
  const int width = images.width + kInfraredLegendWidth;
  std::vector<float> canvas(static_cast<std::size_t>(width) * images.height, 0.12f);
  for (int y = 0; y < images.height; ++y) {
    for (int x = 0; x < images.width; ++x) {
      canvas[static_cast<std::size_t>(y) * width + x] =
          static_cast<float>(tone.grey(radiance[static_cast<std::size_t>(y) * images.width + x]));
    }
  }
  draw_infrared_legend(canvas, width, images.height, 1, images.width, tone);
  std::string error;
  if (!image_files::codec().write_8bit(path.string(), width, images.height, 1, canvas.data(),
                                       png_compression, error)) {
    throw RuntimeFailure("cannot write " + path.string() + ": " + error);
  }
}

void write_visual_png(const std::filesystem::path& path, const FrameImages& images,
                      int png_compression) {
  LITTORAL_CHECK(images.has_visual(), "no visual image");
  Canvas canvas(images.width, images.height, 3);
  for (int y = 0; y < images.height; ++y) {
    for (int x = 0; x < images.width; ++x) {
      const float* linear = &images.visual_rgb[(static_cast<std::size_t>(y) * images.width + x) * 3];
      float* encoded = canvas.at(x, y);
      for (int c = 0; c < 3; ++c) encoded[c] = srgb_encode(linear[c]);
    }
  }
  canvas.save(path, png_compression);
}

void write_json(const std::filesystem::path& path, const nlohmann::json& document) {
  std::ofstream file(path);
  file << document.dump(2) << '\n';
  file.close();
  if (!file) throw RuntimeFailure("cannot write " + path.string());
}

std::pair<double, double> range_preview_scale(const OutputConfig& output,
                                              const RangeStatistics& statistics) {
  const double min_m = output.range_png_min_m.value_or(statistics.min_m);
  double max_m = output.range_png_max_m.value_or(statistics.max_m);
  if (max_m <= min_m) max_m = min_m + 1.0;
  return {min_m, max_m};
}

std::vector<std::filesystem::path> write_frame(AtomicFileSet& files,
                                               const std::filesystem::path& directory,
                                               const std::string& sensor, int frame,
                                               const FrameImages& images,
                                               const OutputConfig& output) {
  std::vector<std::filesystem::path> written;
  auto stage = [&](const char* suffix) {
    written.push_back(directory / frame_file_name(sensor, frame, suffix));
    return files.stage(written.back());
  };
  if (output.exr) {
    write_exr(stage(kExrSuffix), images, sensor + " frame " + std::to_string(frame), output.exr_compression);
  }
  if (output.png && images.has_range()) {
    const auto [min_m, max_m] = range_preview_scale(output, range_statistics(images));
    write_range_png(stage(kRangePngSuffix), images, min_m, max_m, output.png_compression);
  }
  if (output.png && images.has_visual()) {
    write_visual_png(stage(kVisualPngSuffix), images, output.png_compression);
  }
  if (output.png && images.has_mwir()) {
    write_radiance_png(stage(kMwirPngSuffix), images, images.mwir, radiometry::mwir_band(),
                       output.infrared_display, output.png_compression);
  }
  if (output.png && images.has_lwir()) {
    write_radiance_png(stage(kLwirPngSuffix), images, images.lwir, radiometry::lwir_band(),
                       output.infrared_display, output.png_compression);
  }
  if (output.png && images.has_ladar()) {
    const ladar::LadarImages& ladar = images.ladar;
    const auto [min_m, max_m] = range_preview_scale(output, range_statistics(ladar.range_m));
    write_range_png(stage(kLadarRangePngSuffix), images.width, images.height, ladar.range_m, min_m,
                    max_m, output.png_compression);
    write_intensity_png(stage(kLadarIntensityPngSuffix), images.width, images.height,
                        ladar.intensity, output.png_compression);
  }
  return written;
}

std::filesystem::path write_sidecar(AtomicFileSet& files, const std::filesystem::path& directory,
                                    const std::string& sensor, int frame, nlohmann::json sidecar,
                                    const std::vector<std::filesystem::path>& written) {
  nlohmann::json listed = nlohmann::json::array();
  for (const auto& path : written) {
    listed.push_back({{"name", path.filename().string()}, {"bytes", files.staged_bytes(path)}});
  }
  sidecar["files"] = std::move(listed);
  const auto path = directory / frame_file_name(sensor, frame, kSidecarSuffix);
  write_json(files.stage(path), sidecar);
  return path;
}

}  // namespace littoral::output
