#pragma once
// The flythrough's camera and keys, without GL or GLFW: a free-flying sensor
// in the scene frame moved by held keys and mouse drags, and the one-shot keys that change the
// speed, the altitude hold, the sensor mode, take a screenshot or quit.
//   W / S      forward / back (along the view; level while the altitude is held)
//   A / D      left / right          E / Q   up / down (moves the held altitude)
//   mouse drag look (0.1 degree a pixel)   Shift  ten times faster while held
//   = / -      speed x2 / /2 (1 m/s to 2 km/s)   H  altitude hold on / off
//   1 visual   2 MWIR   3 LWIR   4 ladar range   5 ladar intensity   6 ideal range
//   P          screenshot        Esc  quit

#include "core/positions.hpp"

#include <glm/vec2.hpp>

#include <algorithm>

#include <string_view>

namespace littoral::app {

enum class FlyMode { kVisual, kMwir, kLwir, kLadarRange, kLadarIntensity, kRange };
std::string_view to_string(FlyMode mode);

enum class FlyAction { kNone, kMode, kSpeed, kAltitudeHold, kScreenshot, kQuit };

struct FlightInput {
  bool forward = false, back = false, left = false, right = false, up = false, down = false;
  bool boost = false;
  glm::dvec2 drag_px{0.0};
};

class FlightControls {
 public:
  FlightControls(const LocalPosition& start, const Attitude& attitude, double speed_m_s = 50.0);

  // A key pressed (window key codes: upper-case ASCII, 27 for Escape). Returns what it did.
  FlyAction press(int key);
  // Moves the camera for `dt_s` seconds of held input.
  void advance(const FlightInput& input, double dt_s);

  const LocalPosition& position() const { return position_; }
  const Attitude& attitude() const { return attitude_; }
  double speed_m_s() const { return speed_m_s_; }
  void set_speed(double m_s) { speed_m_s_ = std::clamp(m_s, 1.0, 2000.0); }
  bool altitude_hold() const { return altitude_hold_; }
  FlyMode mode() const { return mode_; }

 private:
  LocalPosition position_;
  Attitude attitude_;
  double speed_m_s_;
  bool altitude_hold_ = false;
  FlyMode mode_ = FlyMode::kVisual;
};

}  // namespace littoral::app
