#include "geo/trajectory.hpp"

#include "core/check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace littoral::geo {
namespace {

constexpr int kComponents = 6;  // x, y, z, heading, pitch, roll
using State = std::array<double, kComponents>;

State state_of(const SceneFrame& frame, const Keyframe& key) {
  const LocalPosition p = std::holds_alternative<LocalPosition>(key.position)
                              ? std::get<LocalPosition>(key.position)
                              : frame.to_local(std::get<GeodeticPosition>(key.position));
  return {p.x_m, p.y_m, p.z_m, key.attitude.heading_deg, key.attitude.pitch_deg,
          key.attitude.roll_deg};
}

// Tangent at key i: the secants on either side weighted by the other side's duration.
double tangent(const std::vector<State>& s, std::span<const Keyframe> keys, std::size_t i, int c) {
  const std::size_t last = keys.size() - 1;
  const auto secant = [&](std::size_t a, std::size_t b) {
    return (s[b][c] - s[a][c]) / (keys[b].time_s - keys[a].time_s);
  };
  if (i == 0) return secant(0, 1);
  if (i == last) return secant(last - 1, last);
  const double before = keys[i].time_s - keys[i - 1].time_s;
  const double after = keys[i + 1].time_s - keys[i].time_s;
  return (secant(i - 1, i) * after + secant(i, i + 1) * before) / (before + after);
}

}  // namespace

TrajectoryPoint interpolate_trajectory(const SceneFrame& frame, std::span<const Keyframe> keys,
                                       double time_s) {
  LITTORAL_CHECK(!keys.empty(), "a keyframe");
  std::vector<State> states;
  for (const Keyframe& key : keys) {
    State s = state_of(frame, key);
    if (!states.empty()) {  // unwrap heading to within half a turn of the previous key
      const double previous = states.back()[3];
      s[3] = previous + std::remainder(s[3] - previous, 360.0);
    }
    states.push_back(s);
  }
  State value = states.front();
  if (keys.size() > 1 && time_s >= keys.back().time_s) {
    value = states.back();
  } else if (keys.size() > 1 && time_s > keys.front().time_s) {
    std::size_t i = 0;
    while (keys[i + 1].time_s < time_s) ++i;
    const double h = keys[i + 1].time_s - keys[i].time_s, u = (time_s - keys[i].time_s) / h;
    const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
    const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
    for (int c = 0; c < kComponents; ++c) {
      value[c] = h00 * states[i][c] + h10 * h * tangent(states, keys, i, c) +
                 h01 * states[i + 1][c] + h11 * h * tangent(states, keys, i + 1, c);
    }
  }
  TrajectoryPoint point;
  point.position = {value[0], value[1], value[2]};
  point.attitude.heading_deg = std::fmod(std::fmod(value[3], 360.0) + 360.0, 360.0);
  point.attitude.pitch_deg = std::clamp(value[4], -90.0, 90.0);
  point.attitude.roll_deg = std::remainder(value[5], 360.0);
  return point;
}

}  // namespace littoral::geo
