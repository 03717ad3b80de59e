#include "ocean/foam.hpp"

#include "core/check.hpp"

#include <algorithm>
#include <cmath>

namespace littoral::ocean {

FoamHistory::FoamHistory(const FoamConfig& config) : config_(config) {
  LITTORAL_CHECK(config.lattice_s > 0.0 && config.decay_s > 0.0, "foam time constants > 0");
  terms_ = static_cast<int>(std::ceil(4.0 * config.decay_s / config.lattice_s));
}

const std::vector<float>& FoamHistory::production(WaveCascade& cascade, std::int64_t j) {
  auto found = production_.find(j);
  if (found != production_.end()) return found->second;
  cascade.jacobian(static_cast<double>(j) * config_.lattice_s, scratch_);
  std::vector<float> plane(scratch_.size());
  const float threshold = static_cast<float>(config_.jacobian_threshold);
  const float gain = static_cast<float>(config_.production_per_s * config_.lattice_s);
  for (std::size_t s = 0; s < plane.size(); ++s) {
    plane[s] = gain * std::max(0.0f, threshold - scratch_[s]);
  }
  return production_.emplace(j, std::move(plane)).first->second;
}

const std::vector<float>& FoamHistory::accumulated(WaveCascade& cascade, std::int64_t j) {
  auto found = accumulated_.find(j);
  if (found != accumulated_.end()) return found->second;
  std::vector<float> sum;
  // Oldest term first, always in the same order: the same bytes however t was reached.
  for (std::int64_t i = j - terms_; i <= j; ++i) {
    const std::vector<float>& p = production(cascade, i);
    const float weight = static_cast<float>(
        std::exp(-static_cast<double>(j - i) * config_.lattice_s / config_.decay_s));
    if (sum.empty()) sum.assign(p.size(), 0.0f);
    for (std::size_t s = 0; s < sum.size(); ++s) sum[s] += weight * p[s];
  }
  return accumulated_.emplace(j, std::move(sum)).first->second;
}

FoamHistory::Lattice FoamHistory::advance(WaveCascade& cascade, double t) {
  const double lattice = t / config_.lattice_s;
  const std::int64_t j = static_cast<std::int64_t>(std::floor(lattice));
  // Forget what no later time needs (times are mostly increasing; a jump back recomputes).
  std::erase_if(production_, [&](const auto& e) { return e.first < j - terms_ || e.first > j + 1; });
  std::erase_if(accumulated_, [&](const auto& e) { return e.first < j || e.first > j + 1; });
  Lattice out;
  out.before = &accumulated(cascade, j);
  out.after = &accumulated(cascade, j + 1);
  out.blend = static_cast<float>(lattice - static_cast<double>(j));
  return out;
}

void FoamHistory::coverage(WaveCascade& cascade, double t, std::vector<float>& out) {
  const Lattice lattice = advance(cascade, t);
  cascade.evaluate(t);
  const float* dxx = cascade.field(Field::kDxx);
  const float* dyy = cascade.field(Field::kDyy);
  const float* dxy = cascade.field(Field::kDxy);
  const float threshold = static_cast<float>(config_.jacobian_threshold);
  const float gain = static_cast<float>(config_.production_per_s * config_.lattice_s);
  const float f = lattice.blend;
  out.resize(lattice.before->size());
  for (std::size_t s = 0; s < out.size(); ++s) {
    const float jacobian = (1.0f + dxx[s]) * (1.0f + dyy[s]) - dxy[s] * dxy[s];
    const float now = gain * std::max(0.0f, threshold - jacobian);
    out[s] = 1.0f - std::exp(-((1.0f - f) * (*lattice.before)[s] + f * (*lattice.after)[s] + now));
  }
}

}  // namespace littoral::ocean
