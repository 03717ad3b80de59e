#include "app/flight_controls.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace littoral::app {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kLookDegreesPerPixel = 0.1;
constexpr double kBoost = 10.0;

}  // namespace

std::string_view to_string(FlyMode mode) {
  constexpr std::array<std::string_view, 6> kNames{"visual",      "MWIR",
                                                   "LWIR",        "ladar range",
                                                   "ladar intensity", "ideal range"};
  return kNames[static_cast<std::size_t>(mode)];
}

FlightControls::FlightControls(const LocalPosition& start, const Attitude& attitude,
                               double speed_m_s)
    : position_(start), attitude_(attitude), speed_m_s_(speed_m_s) {}

FlyAction FlightControls::press(int key) {
  if (key >= '1' && key <= '6') {
    mode_ = static_cast<FlyMode>(key - '1');
    return FlyAction::kMode;
  }
  switch (key) {
    case '=':
    case '+':
      speed_m_s_ = std::min(speed_m_s_ * 2.0, 2000.0);
      return FlyAction::kSpeed;
    case '-':
      speed_m_s_ = std::max(speed_m_s_ / 2.0, 1.0);
      return FlyAction::kSpeed;
    case 'H':
      altitude_hold_ = !altitude_hold_;
      return FlyAction::kAltitudeHold;
    case 'P':
      return FlyAction::kScreenshot;
    case 27:
      return FlyAction::kQuit;
    default:
      return FlyAction::kNone;
  }
}

void FlightControls::advance(const FlightInput& input, double dt_s) {
  attitude_.heading_deg =
      std::fmod(attitude_.heading_deg + kLookDegreesPerPixel * input.drag_px.x + 360.0, 360.0);
  attitude_.pitch_deg =
      std::clamp(attitude_.pitch_deg - kLookDegreesPerPixel * input.drag_px.y, -90.0, 90.0);
  const double step = speed_m_s_ * (input.boost ? kBoost : 1.0) * dt_s;
  const double h = attitude_.heading_deg * kDegree;
  const double p = altitude_hold_ ? 0.0 : attitude_.pitch_deg * kDegree;
  const double along = (input.forward ? 1.0 : 0.0) - (input.back ? 1.0 : 0.0);
  const double across = (input.right ? 1.0 : 0.0) - (input.left ? 1.0 : 0.0);
  const double vertical = (input.up ? 1.0 : 0.0) - (input.down ? 1.0 : 0.0);
  // Forward (sin h cos p, cos h cos p, sin p); right (cos h, -sin h, 0) in east-north-up.
  position_.x_m += step * (along * std::sin(h) * std::cos(p) + across * std::cos(h));
  position_.y_m += step * (along * std::cos(h) * std::cos(p) - across * std::sin(h));
  position_.z_m += step * (along * std::sin(p) + vertical);
}

}  // namespace littoral::app
