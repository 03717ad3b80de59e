#pragma once
// The sea surface: cascades of FFT waves (cascade.hpp) for deep water and for a few shallower
// depth bands, blended by the local depth; whitecap foam (foam.hpp); and the physics query
// that boats and tests use. Plain C++; the renderer uploads the same fields it samples here.
//
// Littoral depth (Tessendorf 2001 sec. 3.2 gives omega^2 = g k tanh(k h); docs/design.md "Ocean"):
// each depth band d has its own cascades, with the same random amplitudes as deep water but
// the dispersion at depth d and the spectrum shoaled to d (sea_state.hpp), its significant
// height capped at breaking_ratio * d (a saturated surf zone, Thornton & Guza 1982 give
// Hrms/h ~ 0.4, Hs/h ~ 0.55). Between bands the fields blend linearly in log depth; water
// shallower than the shallowest band fades linearly to a still surface at the shoreline.
//
// Query: the rendered surface is the grid point p moved to p + D(p), at height eta(p), with D
// and eta sampled bilinearly from the fields (wrapped over each patch). sample() inverts that
// map by Newton's method for the p under a world (x, y), then returns eta(p), the normal of the
// displaced surface, and the orbital velocity of the water there.

#include "ocean/cascade.hpp"
#include "ocean/dispersion.hpp"
#include "ocean/foam.hpp"
#include "ocean/sea_state.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace littoral::ocean {

struct OceanConfig {
  SeaState sea;
  int n = 256;                        // FFT size a side, a power of two (64 .. 1024)
  int cascades = 2;
  double first_patch_m = 0.0;         // 0: ten peak wavelengths
  double choppiness = 1.0;            // lambda
  bool velocities = true;             // needed by the physics query's velocity
  // The depth bands' displacement derivatives, which the physics query needs over shallow
  // water (its inversion and normal); drawing needs them for deep water only (its whitecaps),
  // so a sea nothing queries saves three of each band cascade's eight transforms.
  bool band_derivatives = true;
  std::vector<double> depth_bands_m;  // shallow bands besides deep water, e.g. {20, 6, 2}
  double breaking_ratio = 0.55;       // Hs <= ratio * depth in each band
  bool foam = true;
  FoamConfig foam_config;
  std::uint64_t seed = 0;
};

struct BandWeights {
  std::array<int, 2> band{0, 0};        // indices into bands(); 0 = deep water
  std::array<double, 2> weight{0.0, 0.0};
};

struct SurfaceSample {
  double height_m = 0.0;             // above the still-water level
  std::array<double, 3> normal{0.0, 0.0, 1.0};
  std::array<double, 3> velocity_mps{0.0, 0.0, 0.0};
  std::array<double, 2> undisplaced{0.0, 0.0};  // the grid point p whose displacement lands here
  double jacobian = 1.0;
  int iterations = 0;
};

struct WaterPoint {
  double x_m = 0.0, y_m = 0.0;  // scene frame (east, north)
  double depth_m = kDeep;
};

class OceanSurface {
 public:
  explicit OceanSurface(const OceanConfig& config);

  const OceanConfig& config() const { return config_; }
  const std::vector<CascadeSpec>& specs() const { return specs_; }
  // Depth of each band: bands()[0] is deep water (infinity).
  const std::vector<double>& bands() const { return band_depths_; }
  WaveCascade& cascade(int band, int index);
  const WaveCascade& cascade(int band, int index) const;
  BandWeights band_weights(double depth_m) const;
  // Expected significant height 4 sqrt(m0) of each band's cascades after the breaking cap.
  double band_significant_height(int band) const;

  // Evaluates every cascade at time t, cascades in parallel, and brings the deep-water foam
  // lattice up to t (the per-texel foam is left to the consumer: foam() or the GPU).
  void update(double t);
  // update(t), and each deep-water cascade's foam coverage at t (as foam() gives it) into
  // `coverage` (one plane per deep cascade; every plane zero when foam is off), on the same
  // round of threads: each cascade's foam right after its fields, beside the others' transforms.
  void update(double t, std::span<std::vector<float>> coverage);
  // Evaluates deep water and the depth bands listed (indices into bands()) only, for a consumer
  // that samples a few depths (vessel/fleet.hpp: the water under its boats); sampling a depth
  // whose bands were not evaluated at this time is a contract error. No foam.
  void update(double t, std::span<const int> bands);
  double time() const { return time_; }
  // Whether the last update was update(t): every band and the foam lattice at time().
  bool complete() const { return complete_; }
  // The foam lattice of deep-water cascade `index` around time().
  FoamHistory::Lattice foam_lattice(int index) const;
  // Foam coverage of deep-water cascade `index` at time(), N x N in [0, 1] (computed on call;
  // calls for different cascades may run on different threads at once).
  std::vector<float> foam(int index);
  void foam(int index, std::vector<float>& out);

  SurfaceSample sample(const WaterPoint& point) const;
  void sample(std::span<const WaterPoint> points, std::span<SurfaceSample> out) const;

  // Footprint of the evaluated fields (bytes) and the FFTs one update() runs.
  std::size_t field_bytes() const;
  int transforms_per_update() const;

 private:
  OceanConfig config_;
  std::vector<CascadeSpec> specs_;
  std::vector<double> band_depths_;
  std::vector<double> band_hs_;
  std::vector<std::unique_ptr<WaveCascade>> cascades_;  // band-major
  std::vector<double> band_time_;                       // when each band was last evaluated
  std::vector<std::unique_ptr<FoamHistory>> foam_history_;
  std::vector<FoamHistory::Lattice> foam_lattice_;
  double time_ = 0.0;
  bool complete_ = false;
};

}  // namespace littoral::ocean
