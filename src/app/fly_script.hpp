#pragma once
// Scripted input for `littoral fly --script FILE` (tests in Xvfb, reproducible demos): one
// command a line, '#' starts a comment; every command runs for whole frames of 1/30 s.
//   hold KEYS N [DX DY]  hold the keys (e.g. W, WA, E) for N frames, dragging DX, DY pixels in
//                   each (a turn: `hold W 1800 2 0` flies a circle)
//   speed M         the flight speed from this frame on, m/s (1 to 2000)
//   press KEY       press a key (as typed: W, 4, =, P, ...; "Esc" for Escape), then one frame
//   drag DX DY      drag the mouse DX, DY pixels over one frame
//   frames N        N frames without input
// The flight ends after the last command.

#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace littoral::app {

struct ScriptFrame {
  std::string held;         // keys held this frame (upper-case ASCII)
  std::vector<int> presses;  // keys pressed at its start
  glm::dvec2 drag_px{0.0};
  double speed_m_s = 0.0;   // > 0: the speed from this frame on
};

class FlyScript {
 public:
  // Throws InputError naming the file, the line and what was expected.
  static FlyScript read(const std::filesystem::path& path);

  // The next frame's input; false once the script is done.
  bool next(ScriptFrame& frame);

 private:
  std::vector<ScriptFrame> frames_;
  std::size_t at_ = 0;
};

}  // namespace littoral::app
