#pragma once
// The images of a frame as a person looks at them (the flythrough's window and screenshots):
// sRGB visual, colour-coded range (the frame's own scale, black where nothing was seen or
// detected), logarithmic ladar intensity, IR radiance in grey through the frame's tone curve
// (infrared_tone.hpp) with its legend at the right edge; scaled to a display size (nearest
// pixel) and with lines of HUD text at the top left.

#include "output/frame_images.hpp"
#include "output/infrared_tone.hpp"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace littoral::output {

enum class DisplayKind { kVisual, kRange, kLadarRange, kLadarIntensity, kMwir, kLwir };

struct Rgb8Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // rows from the top
};

// Whether `images` holds what `kind` shows.
bool can_display(const FrameImages& images, DisplayKind kind);

// Needs can_display(images, kind).
Rgb8Image display_image(const FrameImages& images, DisplayKind kind, int width, int height,
                        const std::vector<std::string>& hud_lines = {},
                        const InfraredDisplay& infrared = {});

void write_png(const std::filesystem::path& path, const Rgb8Image& image);

// The log10 range [lo, hi] of an intensity image's positive values: its 1st and 99.5th
// percentiles (1 and 10 when none is positive).
std::pair<double, double> intensity_scale(std::span<const float> intensity);

}  // namespace littoral::output
