#include "output/infrared_tone.hpp"

#include "core/check.hpp"
#include "core/image_files.hpp"
#include "core/log.hpp"
#include "radiometry/planck.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace littoral::output {
namespace {

constexpr int kBins = 256;
constexpr double kPlateau = 4.0;        // a bin's count clipped at this times the mean
constexpr double kLinearShare = 0.2;    // of the linear stretch in the plateau curve
constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

double percentile(const std::vector<float>& sorted, double p) {
  return sorted[static_cast<std::size_t>(p * static_cast<double>(sorted.size() - 1))];
}

// Piecewise-linear interpolation of `to` at `value` on the increasing knots `from`.
double interpolate(const std::vector<double>& from, const std::vector<double>& to, double value) {
  if (value <= from.front()) return to.front();
  if (value >= from.back()) return to.back();
  const auto upper = std::upper_bound(from.begin(), from.end(), value);
  const std::size_t k = static_cast<std::size_t>(upper - from.begin());
  const double f = (value - from[k - 1]) / (from[k] - from[k - 1]);
  return to[k - 1] + f * (to[k] - to[k - 1]);
}

}  // namespace

InfraredTone InfraredTone::make(std::span<const float> radiance, const radiometry::SpectralBand& band,
                                const InfraredDisplay& display) {
  InfraredTone tone;
  tone.band_ = band;
  if (display.gain == InfraredGain::kFixed) {
    LITTORAL_CHECK(display.fixed_max_k > display.fixed_min_k && display.fixed_min_k > 0.0,
                   "a fixed range of rising temperatures");
    tone.radiance_ = {radiometry::band_radiance(band.lo_m, band.hi_m, display.fixed_min_k),
                      radiometry::band_radiance(band.lo_m, band.hi_m, display.fixed_max_k)};
    tone.grey_ = {0.0, 1.0};
    return tone;
  }
  std::vector<float> sorted;
  sorted.reserve(radiance.size());
  for (const float value : radiance) {
    if (std::isfinite(value)) sorted.push_back(value);
  }
  std::sort(sorted.begin(), sorted.end());
  const bool linear = display.gain == InfraredGain::kLinear;
  double lo = sorted.empty() ? 0.0 : percentile(sorted, linear ? 0.01 : 0.005);
  double hi = sorted.empty() ? 1.0 : percentile(sorted, linear ? 0.99 : 0.995);
  if (!(hi > lo)) hi = lo + std::max(1e-9, 1e-3 * std::abs(lo));
  if (linear || sorted.empty()) {
    tone.radiance_ = {lo, hi};
    tone.grey_ = {0.0, 1.0};
    return tone;
  }
  std::vector<double> counts(kBins, 0.0);
  double inside = 0.0;
  for (const float value : sorted) {
    if (value < lo || value > hi) continue;
    const int bin = std::min(kBins - 1, static_cast<int>((value - lo) / (hi - lo) * kBins));
    counts[static_cast<std::size_t>(bin)] += 1.0;
    inside += 1.0;
  }
  const double plateau = kPlateau * inside / kBins;
  double total = 0.0;
  for (double& c : counts) total += (c = std::min(c, plateau));
  double cumulative = 0.0;
  for (int k = 0; k <= kBins; ++k) {
    tone.radiance_.push_back(lo + (hi - lo) * k / kBins);
    const double equalised = total > 0.0 ? cumulative / total : static_cast<double>(k) / kBins;
    tone.grey_.push_back((1.0 - kLinearShare) * equalised + kLinearShare * k / kBins);
    if (k < kBins) cumulative += counts[static_cast<std::size_t>(k)];
  }
  return tone;
}

double InfraredTone::grey(double radiance) const { return interpolate(radiance_, grey_, radiance); }

double InfraredTone::radiance_at(double grey) const { return interpolate(grey_, radiance_, grey); }

double InfraredTone::temperature_at(double grey) const {
  const double radiance = radiance_at(grey);
  if (!(radiance > 0.0)) return NAN;
  return radiometry::brightness_temperature(band_.lo_m, band_.hi_m, radiance);
}

void draw_infrared_legend(std::span<float> canvas, int width, int height, int channels, int x,
                          const InfraredTone& tone) {
  LITTORAL_CHECK(canvas.size() == static_cast<std::size_t>(width) * height * channels &&
                     x >= 0 && x + kInfraredLegendWidth <= width,
                 "a canvas with room for the legend");
  for (int y = 0; y < height; ++y) {  // a dark panel, so that labels read over a white image
    float* row = &canvas[(static_cast<std::size_t>(y) * width + x) * channels];
    std::fill(row, row + static_cast<std::size_t>(kInfraredLegendWidth) * channels, 0.12f);
  }
  const int font_px = std::clamp(height / 24, 9, 14);
  const int top = std::max(font_px + 6, height / 10), bottom = height - 1 - std::min(12, height / 10);
  for (int y = top; y <= bottom; ++y) {
    const float g = bottom == top ? 0.0f : static_cast<float>(bottom - y) / static_cast<float>(bottom - top);
    for (int i = x + 6; i < x + 20; ++i) {
      float* pixel = &canvas[(static_cast<std::size_t>(y) * width + i) * channels];
      std::fill(pixel, pixel + channels, g);
    }
  }
  if (height < 4 * font_px) return;  // too small for readable labels
  const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const image_files::ImageCodec& codec = image_files::codec();
  std::string error;
  bool drawn = codec.render_text(canvas.data(), width, height, channels, x + 4, top - 5,
                                 "W/(m2 sr)   K", font_px, kFont, white, error);
  constexpr int kLabels = 5;
  for (int i = 0; drawn && i < kLabels; ++i) {
    const double g = static_cast<double>(i) / (kLabels - 1);
    const int y = bottom - static_cast<int>(std::lround(g * (bottom - top)));
    char label[48];
    std::snprintf(label, sizeof label, "%.3g  %.1f", tone.radiance_at(g), tone.temperature_at(g));
    drawn = codec.render_text(canvas.data(), width, height, channels, x + 24, y + font_px / 2, label,
                              font_px, kFont, white, error);
  }
  if (!drawn) log::warn("IR legend labels left out: {}", error);
}

}  // namespace littoral::output
