#pragma once
// Slope statistics of the sea surface: what the FFT cascades resolve, and the clean-sea total
// the sun glint's sub-grid model needs (Cox & Munk 1954). Plain C++.

#include "ocean/ocean_surface.hpp"

namespace littoral::ocean {

// Mean square slope of the waves the cascades resolve: the sum of k^2 times each mode's height
// variance over the deep-water cascades (the rest of the sea's slope variance is left to a
// sub-grid glint model).
double resolved_slope_variance(const OceanSurface& ocean);

// Cox & Munk (1954) mean square slope of a clean sea surface at wind speed U (m/s, 12.5 m):
// 0.003 + 5.12e-3 U.
double cox_munk_slope_variance(double wind_speed_mps);

}  // namespace littoral::ocean
