#include "data-prep/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace littoral::prep {

Progress::Progress(bool enabled) : enabled_(enabled), terminal_(isatty(STDERR_FILENO) != 0) {}

void Progress::begin(std::string step) {
  step_ = std::move(step);
  start_ = std::chrono::steady_clock::now();
  last_line_ = start_ - std::chrono::seconds(10);
  last_decile_ = -1;
  last_percent_ = -1;
  update(0.0);
}

void Progress::update(double fraction) {
  if (!enabled_) return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int percent = static_cast<int>(std::floor(fraction * 100.0));
  const int decile = percent / 10;
  if (terminal_ ? percent == last_percent_ : decile == last_decile_) return;
  last_percent_ = percent;
  last_decile_ = decile;
  // Off a terminal, a line every 10 % but at most one every 2 s, so logs stay short.
  const auto now = std::chrono::steady_clock::now();
  if (!terminal_ && now - last_line_ < std::chrono::seconds(2)) return;
  last_line_ = now;
  draw(fraction, false);
}

void Progress::end() {
  if (!enabled_) return;
  draw(1.0, true);
}

void Progress::draw(double fraction, bool final) {
  constexpr int kWidth = 30;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int filled = static_cast<int>(std::lround(fraction * kWidth));
  const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                          std::string(static_cast<std::size_t>(kWidth - filled), '.');
  char timing[64];
  if (final) {
    std::snprintf(timing, sizeof timing, "done in %.1f s", elapsed);
  } else if (fraction > 0.02) {
    std::snprintf(timing, sizeof timing, "ETA %.0f s", elapsed * (1.0 - fraction) / fraction);
  } else {
    std::snprintf(timing, sizeof timing, "ETA --");
  }
  std::fprintf(stderr, "%s%-28s [%s] %3d%%  %-16s%s", terminal_ ? "\r" : "", step_.c_str(),
               bar.c_str(), static_cast<int>(fraction * 100.0), timing,
               terminal_ && !final ? "" : "\n");
  std::fflush(stderr);
}

int Progress::gdal_callback(double fraction, const char* /*message*/, void* progress) {
  static_cast<Progress*>(progress)->update(fraction);
  return 1;
}

}  // namespace littoral::prep
