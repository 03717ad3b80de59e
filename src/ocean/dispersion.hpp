#pragma once
// Linear gravity-wave dispersion (Tessendorf 2001, sec. 3.2; any linear wave theory text):
// omega^2 = g k tanh(k h) for depth h, omega^2 = g k in deep water. Plain C++.

#include <limits>

namespace littoral::ocean {

inline constexpr double kGravity = 9.80665;   // m/s^2
inline constexpr double kDeep = std::numeric_limits<double>::infinity();

// Angular frequency (rad/s) of wavenumber k (rad/m) in depth h (m; kDeep for deep water).
double angular_frequency(double k, double depth_m = kDeep);

// The wavenumber of angular frequency omega in depth h: the inverse of angular_frequency(),
// by Newton's method from Fenton's explicit start; exact to rounding for any k h.
double wavenumber(double omega, double depth_m = kDeep);

// Phase and group speeds (m/s) of wavenumber k in depth h.
double phase_speed(double k, double depth_m = kDeep);
double group_speed(double k, double depth_m = kDeep);

// The wavenumber whose phase speed is c in depth h: g / c^2 in deep water, else the root of
// g tanh(k h) / k = c^2 by Newton's method. Gravity waves are no faster than sqrt(g h): 0 when
// c >= sqrt(g h) (no wave of that speed exists) or c <= 0.
double wavenumber_of_phase_speed(double c_mps, double depth_m = kDeep);

}  // namespace littoral::ocean
