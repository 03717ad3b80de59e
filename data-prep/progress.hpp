#pragma once
// A progress bar with ETA on stderr for prep's long steps, fed by GDAL's progress callbacks or by
// prep's own passes. On a terminal it redraws one line; otherwise it prints a line every 10 %.
// A disabled Progress (--quiet) prints nothing.

#include <chrono>
#include <string>

namespace littoral::prep {

class Progress {
 public:
  explicit Progress(bool enabled);

  void begin(std::string step);        // starts a step at 0 %
  void update(double fraction);        // 0..1 within the current step
  void end();                          // the step is done (prints its time)

  // GDALProgressFunc: pass the Progress as the user data.
  static int gdal_callback(double fraction, const char* message, void* progress);

 private:
  void draw(double fraction, bool final);

  bool enabled_;
  bool terminal_;
  std::string step_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_line_;
  int last_decile_ = -1;
  int last_percent_ = -1;
};

}  // namespace littoral::prep
