#pragma once
// What a flight measured, frame by frame: its times, the finest level drawn, resident memory
// and the streamer's counters (clipmap/streamer.hpp); written as CSV by `littoral fly
// --timings FILE` and summed up at the end of every flight (medians, 99th percentiles and
// maxima; the memory after the first minute against the last). The soak (scripts/soak.sh,
// docs/reliability.md) reads both.

#include "clipmap/streamer.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace littoral::app {

struct FlyFrameRecord {
  double wall_s = 0.0;       // since the flight began
  double frame_ms = 0.0;     // render, display and swap
  double update_ms = 0.0;    // the clipmap's level update (land and water) and upload
  double ocean_ms = 0.0;     // the sea's evaluation on the render thread (0.01 when done ahead)
  int first_level = 0;
  bool lowered = false;      // streaming drew fewer levels than the height asks for
  double rss_mb = 0.0;
  double heap_mb = 0.0;         // malloc's bytes in use (heap_mb below)
  double gdal_cache_mb = 0.0;   // GDAL's raster block cache in use
  clipmap::StreamCounters stream;
};

// The process's resident set size, MiB (Linux /proc/self/statm; 0 where it cannot be read).
double resident_mb();
// The bytes malloc has handed out and not had back, MiB, over every arena and its mapped
// chunks (glibc mallinfo2): the part of the resident set that the process's own allocations
// (and its libraries') hold, against mapped files, driver memory and malloc's free lists.
double heap_mb();
// GDAL's raster block cache in use, MiB (bounded by GDAL_CACHEMAX).
double gdal_cache_mb();

class FlyLog {
 public:
  // Throws InputError naming `csv` when it cannot be created.
  explicit FlyLog(const std::optional<std::filesystem::path>& csv);
  void add(int frame, const FlyFrameRecord& record);
  // Frames, times, memory and counters, on a few lines.
  std::string summary() const;

 private:
  std::optional<std::filesystem::path> path_;
  std::ofstream csv_;
  // What the summary needs of each frame (16 bytes a frame, not the whole record).
  std::vector<double> frame_ms_, update_ms_;
  int lowered_ = 0;
  double rss_max_mb_ = 0.0;
  std::optional<double> rss_minute_mb_;
  FlyFrameRecord last_;
};

}  // namespace littoral::app
