#pragma once
// The flash ladar's images of one frame (ladar_frame.hpp), at the detector resolution, row 0
// the top row: what the signal model measured per detector. Plain data.

#include <vector>

namespace littoral::ladar {

struct LadarImages {
  int subsamples = 1;
  std::vector<float> range_m;       // measured range of the chosen return; NaN: no detection
  std::vector<float> intensity;     // measured irradiance at the aperture, W/m^2
  std::vector<float> passive;       // noise-free passive background in the laser band, W/m^2
  std::vector<float> valid;         // 1 where a range was detected, else 0
  std::vector<float> first_m;       // with subsamples > 1: first, strongest, last returns
  std::vector<float> strongest_m;
  std::vector<float> last_m;

  bool empty() const { return range_m.empty(); }
  bool has_returns() const { return !first_m.empty(); }
};

}  // namespace littoral::ladar
