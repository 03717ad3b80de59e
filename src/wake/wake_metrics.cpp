#include "wake/wake_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace littoral::wake {

WaveParticles run_slender_hull(const SlenderHullRun& run, const WakeConfig& config,
                               WaveParticles::DepthAt depth) {
  WaveParticles wake(config, std::move(depth));
  const auto launch_every = std::max<long>(1, std::lround(config.launch_interval_s / run.step_s));
  const long steps = std::lround(run.time_s / run.step_s);
  // Half the beam pushed aside a side at the bow and filled at the stern over an interval.
  const double volume =
      0.5 * run.beam_m * run.draft_m * run.speed_mps * static_cast<double>(launch_every) * run.step_s;
  for (long i = 1; i <= steps; ++i) {
    wake.step(run.step_s);
    if (i % launch_every != 0) continue;
    const double x = run.speed_mps * static_cast<double>(i) * run.step_s;
    std::vector<WakeSource> sources;
    for (const double side : {1.0, -1.0}) {
      for (const double end : {0.5, -0.5}) {
        WakeSource s;
        s.volume_m3 = end > 0.0 ? volume : -volume;
        s.x_m = x + end * run.length_m;
        s.vx_mps = run.speed_mps;
        s.side_x = 0.0;
        s.side_y = side;
        s.bin = (side > 0.0 ? 0 : 2) + (end > 0.0 ? 0 : 1);
        sources.push_back(s);
      }
    }
    wake.launch(sources);
  }
  return wake;
}

double envelope_angle_deg(const HeightField& height, double bow_x, double wavelength_m, double d0_m,
                          double d1_m) {
  std::vector<double> angles;
  for (int i = 0; i <= 10; ++i) {
    const double d = d0_m + 0.1 * i * (d1_m - d0_m);
    double best = 0.0, best_y = 0.0;
    for (double y = 0.05 * d; y <= 1.2 * d; y += 0.005 * d) {
      double peak = 0.0;
      for (double x = -0.5 * wavelength_m; x <= 0.5 * wavelength_m; x += wavelength_m / 16.0) {
        peak = std::max(peak, std::abs(height(bow_x - d + x, y)));
      }
      if (peak > best) best = peak, best_y = y;
    }
    angles.push_back(std::atan2(best_y, d) * 180.0 / std::numbers::pi);
  }
  std::sort(angles.begin(), angles.end());
  return angles[angles.size() / 2];
}

double track_wavelength_m(const HeightField& height, double bow_x, double d0_m, double d1_m) {
  std::vector<double> crossings;
  double last = height(bow_x - d0_m, 0.0);
  for (double d = d0_m; d <= d1_m; d += 0.01) {
    const double h = height(bow_x - d, 0.0);
    if ((h > 0.0) != (last > 0.0)) crossings.push_back(d);
    last = h;
  }
  if (crossings.size() < 3) return 0.0;
  return 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

}  // namespace littoral::wake
