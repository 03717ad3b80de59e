#pragma once
// The flash ladar's images of one frame (ladar_frame.hpp), at the detector resolution, row 0
// the top row: what the signal model measured per detector. Plain data.

#include "ladar/passive_background.hpp"

#include <vector>

namespace littoral::ladar {

// What one return of each detector hit (NaN where the detector has no such return): its
// noise-free range, its measured irradiance (W/m^2), its number among the detector's detected
// returns (1 = nearest), and from its dominant G-buffer sample (the one giving most of its
// laser signal) the surface's material code and the angle between the ray and the surface's
// normal (degrees). A false alarm has a number and an intensity, and NaN for the rest.
struct EchoImages {
  std::vector<float> ideal_range_m;
  std::vector<float> intensity;
  std::vector<float> number;
  std::vector<float> material;
  std::vector<float> incidence_deg;

  bool empty() const { return number.empty(); }
};

struct LadarImages {
  int subsamples = 1;
  std::vector<float> range_m;       // measured range of the chosen return; NaN: no detection
  std::vector<float> intensity;     // measured irradiance at the aperture, W/m^2
  std::vector<float> passive;       // noise-free passive background in the laser band, W/m^2
  std::vector<float> valid;         // 1 where a range was detected, else 0
  std::vector<float> first_m;       // with subsamples > 1: first, strongest, last returns
  std::vector<float> strongest_m;
  std::vector<float> last_m;
  std::vector<float> returns;       // detected returns per detector (0 where none)
  EchoImages chosen;                // the return in range_m
  EchoImages first, strongest, last;  // with subsamples > 1
  PassiveTerms passive_sum;         // the passive image's sum over detectors, by source

  bool empty() const { return range_m.empty(); }
  bool has_returns() const { return !first_m.empty(); }
};

}  // namespace littoral::ladar
