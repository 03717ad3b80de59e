#include "app/fly_script.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace littoral::app {
namespace {

int key_of(const std::string& text) {
  if (text == "Esc") return 27;
  if (text.size() == 1) return std::toupper(static_cast<unsigned char>(text[0]));
  return -1;
}

}  // namespace

FlyScript FlyScript::read(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path.string() + ": no such script file");
  FlyScript script;
  std::string line;
  double pending_speed = 0.0;   // a `speed` line applies to the next frame
  for (int number = 1; std::getline(file, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string command;
    if (!(words >> command)) continue;
    const std::size_t before = script.frames_.size();
    const auto fail = [&](const std::string& expected) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": '" + command +
                       "': expected " + expected);
    };
    if (command == "hold") {
      std::string keys;
      int count = 0;
      if (!(words >> keys >> count) || count < 1 || count > 100000) {
        fail("hold KEYS FRAMES [DX DY] (1 to 100000 frames)");
      }
      glm::dvec2 drag{0.0};
      if (words >> drag.x && !(words >> drag.y)) fail("hold KEYS FRAMES [DX DY]: both DX and DY");
      std::transform(keys.begin(), keys.end(), keys.begin(), [](unsigned char c) { return std::toupper(c); });
      script.frames_.insert(script.frames_.end(), static_cast<std::size_t>(count), ScriptFrame{keys, {}, drag});
    } else if (command == "speed") {
      double speed = 0.0;
      if (!(words >> speed) || !(speed >= 1.0 && speed <= 2000.0)) fail("speed M (1 to 2000 m/s)");
      pending_speed = speed;
      continue;
    } else if (command == "press") {
      std::string key;
      if (!(words >> key) || key_of(key) < 0) fail("press KEY (one character, or Esc)");
      script.frames_.push_back(ScriptFrame{"", {key_of(key)}, {}});
    } else if (command == "drag") {
      double dx = 0.0, dy = 0.0;
      if (!(words >> dx >> dy)) fail("drag DX DY (pixels)");
      script.frames_.push_back(ScriptFrame{"", {}, {dx, dy}});
    } else if (command == "frames") {
      int count = 0;
      if (!(words >> count) || count < 1 || count > 100000) fail("frames N (1 to 100000)");
      script.frames_.insert(script.frames_.end(), static_cast<std::size_t>(count), ScriptFrame{});
    } else {
      fail("one of hold, press, drag, frames, speed");
    }
    std::string extra;
    words.clear();
    if (words >> extra) fail("nothing after the command's arguments, not '" + extra + "'");
    if (pending_speed > 0.0 && script.frames_.size() > before) {
      script.frames_[before].speed_m_s = pending_speed;   // this command's first frame
      pending_speed = 0.0;
    }
  }
  return script;
}

bool FlyScript::next(ScriptFrame& frame) {
  if (at_ >= frames_.size()) return false;
  frame = frames_[at_++];
  return true;
}

}  // namespace littoral::app
