#include "ocean/slopes.hpp"

namespace littoral::ocean {

double resolved_slope_variance(const OceanSurface& ocean) {
  double variance = 0.0;
  for (int c = 0; c < static_cast<int>(ocean.specs().size()); ++c) {
    for (const auto& [k, mode_variance] : ocean.cascade(0, c).mode_variances()) {
      variance += k * k * mode_variance;
    }
  }
  return variance;
}

double cox_munk_slope_variance(double wind_speed_mps) { return 0.003 + 5.12e-3 * wind_speed_mps; }

}  // namespace littoral::ocean
