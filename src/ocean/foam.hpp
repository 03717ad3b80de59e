#pragma once
// Whitecap foam of one cascade (Tessendorf 2001 sec. 4.5 uses the Jacobian J of the choppy
// map: J < 1 where the surface is compressed, J < 0 where it folds over). Foam is produced
// where J falls under a threshold and decays exponentially with time constant tau:
//   F(t) = sum over lattice times t_j <= t of dt e^{-(t - t_j) / tau} g max(0, J_thr - J(t_j)),
// sampled on a fixed time lattice t_j = j dt and interpolated linearly between lattice points,
// plus the whitecaps of the current frame; coverage = 1 - e^{-F}. Because F(t) depends on t
// alone (never on which frames were rendered before), frames rendered in any order or in shards
// get the same foam. The sum is cut after 4 tau (e^{-4} < 2%).

#include "ocean/cascade.hpp"

#include <cstdint>
#include <map>
#include <vector>

namespace littoral::ocean {

struct FoamConfig {
  double jacobian_threshold = 0.3;  // foam forms where J < this
  double production_per_s = 2.0;    // g
  double decay_s = 2.0;             // tau
  double lattice_s = 0.5;           // dt
};

class FoamHistory {
 public:
  explicit FoamHistory(const FoamConfig& config);

  // The accumulated foam F at the lattice points around t and the blend between them:
  // F(t) = (1 - blend) before + blend after. Computes (and caches) what it has not yet.
  struct Lattice {
    const std::vector<float>* before = nullptr;
    const std::vector<float>* after = nullptr;
    float blend = 0.0f;
  };
  Lattice advance(WaveCascade& cascade, double t);

  // Foam coverage in [0, 1] at time t on the cascade's N x N grid, from advance(t) and the
  // cascade's fields evaluated at t (for the current whitecaps). A renderer does the same per
  // texel on the GPU from the two lattice planes.
  void coverage(WaveCascade& cascade, double t, std::vector<float>& out);

  std::size_t cached_planes() const { return production_.size() + accumulated_.size(); }

 private:
  const std::vector<float>& production(WaveCascade& cascade, std::int64_t j);
  const std::vector<float>& accumulated(WaveCascade& cascade, std::int64_t j);

  FoamConfig config_;
  int terms_ = 0;
  std::map<std::int64_t, std::vector<float>> production_;   // g max(0, J_thr - J(t_j)) dt
  std::map<std::int64_t, std::vector<float>> accumulated_;  // F(t_j)
  std::vector<float> scratch_;
};

}  // namespace littoral::ocean
