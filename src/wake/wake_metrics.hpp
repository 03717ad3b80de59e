#pragma once
// Measuring a wake (the tests' and the benchmark's closed-form checks, docs/design.md "Wakes and
// surface effects"): a slender hull driven at a constant speed along +x (sources at bow and
// stern, each side, the hull's half section swept each launch), and, on any height field in
// that frame, the wedge's half-angle where the envelope peaks and the transverse wavelength on
// the track. Plain C++.

#include "wake/wave_particles.hpp"

#include <functional>

namespace littoral::wake {

struct SlenderHullRun {
  double speed_mps = 4.0;
  double length_m = 10.0, beam_m = 1.0, draft_m = 0.5;
  double time_s = 100.0;   // from x = 0 at t = 0; the bow ends at speed * time + length / 2
  double step_s = 1.0 / 30.0;
};

// The particles after the run (the sources launched every config.launch_interval_s).
WaveParticles run_slender_hull(const SlenderHullRun& run, const WakeConfig& config,
                               WaveParticles::DepthAt depth = {});

using HeightField = std::function<double(double x_m, double y_m)>;

// For distances d0..d1 behind `bow_x` (11 of them), the lateral offset of the largest |height|
// within half a wavelength along the track, as an angle from the track (degrees); the median.
double envelope_angle_deg(const HeightField& height, double bow_x, double wavelength_m, double d0_m,
                          double d1_m);

// Twice the mean spacing of the height's zero crossings on the track from d0 to d1 behind the
// bow (1 cm steps); 0 with fewer than three crossings.
double track_wavelength_m(const HeightField& height, double bow_x, double d0_m, double d1_m);

}  // namespace littoral::wake
