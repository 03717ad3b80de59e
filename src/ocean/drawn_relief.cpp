#include "ocean/drawn_relief.hpp"

#include <cmath>
#include <numbers>

namespace littoral::ocean {

double interpolated_variance_fraction(double spacing_m, double wavelength_m) {
  return (2.0 + std::cos(2.0 * std::numbers::pi * spacing_m / wavelength_m)) / 3.0;
}

double relief_cell_m(const SeaState& sea) { return peak_wavelength(sea) / 16.0; }

double range_step_cell_m(const SeaState& sea) { return peak_wavelength(sea) / 32.0; }

}  // namespace littoral::ocean
