#pragma once
// How an IR image becomes grey for a person (the PNG previews and the flythrough's MWIR/LWIR
// modes): a monotone tone curve from in-band radiance to grey, chosen per frame as a thermal
// camera's automatic gain control chooses it, and a legend bar labelled in radiance and apparent
// (blackbody brightness) temperature. Three gains:
// - "plateau" (default): plateau histogram equalisation (Vickers, "Plateau equalization
//   algorithm for real-time display of high-quality infrared imagery", Opt. Eng. 35(7), 1996):
//   the histogram of the radiances between their 0.5th and 99.5th percentiles in 256 bins, each
//   bin's count clipped at 4 times the mean so a large uniform area (the sea) cannot take the
//   whole scale, its cumulative sum the curve, mixed 4:1 with the linear stretch so that grey
//   rises strictly with radiance; a coast shows both the sea's and the land's structure;
// - "linear": linear between the 1st and 99th percentiles;
// - "fixed": linear between the band radiances of two apparent temperatures (the same scale for
//   every frame of a flight).
// Plain C++ (the legend's text through the image module).

#include "radiometry/band.hpp"

#include <array>
#include <span>
#include <string_view>
#include <vector>

namespace littoral::output {

enum class InfraredGain { kPlateau, kLinear, kFixed };
inline constexpr std::array<std::string_view, 3> kInfraredGainNames{"plateau", "linear", "fixed"};

struct InfraredDisplay {
  InfraredGain gain = InfraredGain::kPlateau;
  double fixed_min_k = 270.0;  // with kFixed: the apparent temperatures at black and white
  double fixed_max_k = 320.0;
};

class InfraredTone {
 public:
  // The curve for `radiance` (W m^-2 sr^-1 in `band`; non-finite values are left out).
  static InfraredTone make(std::span<const float> radiance, const radiometry::SpectralBand& band,
                           const InfraredDisplay& display);

  double grey(double radiance) const;        // in [0, 1], clamped outside the curve
  double radiance_at(double grey) const;     // the inverse, on [0, 1]
  double temperature_at(double grey) const;  // apparent temperature (K) of radiance_at; NaN <= 0
  const radiometry::SpectralBand& band() const { return band_; }

 private:
  radiometry::SpectralBand band_;
  std::vector<double> radiance_, grey_;  // knots, both strictly increasing
};

// The legend on a dark panel in columns [x, x + kInfraredLegendWidth) of a float canvas
// (`channels` a pixel, rows from the top): a grey bar from black (bottom) to white (top) and
// labels to its right, "L  T" at five greys (radiance in W m^-2 sr^-1, apparent temperature in
// K); labels are left out where the canvas is under 4 text lines high.
inline constexpr int kInfraredLegendWidth = 150;  // pixels the bar and its labels need
void draw_infrared_legend(std::span<float> canvas, int width, int height, int channels, int x,
                          const InfraredTone& tone);

}  // namespace littoral::output
