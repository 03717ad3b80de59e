#pragma once
// How finely the drawn sea is sampled to keep the waves' relief (docs/design.md, "Ocean": the
// drawn sea's significant height at altitude). Triangles interpolate linearly between vertices
// h apart, which keeps (2 + cos 2 pi h / lambda) / 3 of a sinusoid's variance along the grid's
// axis (averaged over its phase): 97.5 % at lambda / 16, 99.4 % at lambda / 32. The water levels
// keep cells of relief_cell_m or finer however high the sensor, and on levels coarser than
// range_step_cell_m each sea pixel steps its range to the waves' surface (shaders/water.frag).
// Plain C++.

#include "ocean/sea_state.hpp"

namespace littoral::ocean {

// The variance a sinusoid of wavelength `wavelength_m` keeps when linearly interpolated between
// samples `spacing_m` apart, averaged over its phase: (2 + cos(2 pi h / lambda)) / 3.
double interpolated_variance_fraction(double spacing_m, double wavelength_m);

// The coarsest cell the water levels keep: the peak wavelength over 16 (0 for a flat sea).
double relief_cell_m(const SeaState& sea);
// Cells coarser than this get the range step: the peak wavelength over 32 (0 for a flat sea).
double range_step_cell_m(const SeaState& sea);

}  // namespace littoral::ocean
