#include "app/fly_log.hpp"

#include "app/bench_support.hpp"
#include "core/error.hpp"

#include <gdal.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace littoral::app {
namespace {

std::string times_line(const char* name, const std::vector<double>& ms) {
  char line[160];
  std::snprintf(line, sizeof line, "%s ms: median %.1f, p99 %.1f, max %.1f", name, median(ms),
                percentile(ms, 0.99), *std::max_element(ms.begin(), ms.end()));
  return line;
}

}  // namespace

double gdal_cache_mb() { return static_cast<double>(GDALGetCacheUsed64()) / (1 << 20); }

double heap_mb() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd) / (1 << 20);
}

double resident_mb() {
  std::FILE* file = std::fopen("/proc/self/statm", "r");
  if (!file) return 0.0;
  long pages = 0, resident = 0;
  const int read = std::fscanf(file, "%ld %ld", &pages, &resident);
  std::fclose(file);
  return read == 2 ? static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20) : 0.0;
}

FlyLog::FlyLog(const std::optional<std::filesystem::path>& csv) : path_(csv) {
  if (!csv) return;
  csv_.open(*csv);
  if (!csv_) throw InputError(csv->string() + ": cannot be created (--timings)");
  csv_ << "frame,wall_s,frame_ms,update_ms,first_level,lowered,rss_mb,heap_mb,gdal_cache_mb,"
          "strips_served,bytes_read,blocking_fills,levels_waiting,levels_deferred,read_failures,"
          "outages,latency_ms_max,ocean_ms\n";
}

void FlyLog::add(int frame, const FlyFrameRecord& r) {
  frame_ms_.push_back(r.frame_ms);
  update_ms_.push_back(r.update_ms);
  lowered_ += r.lowered;
  rss_max_mb_ = std::max(rss_max_mb_, r.rss_mb);
  if (!rss_minute_mb_ && r.wall_s >= 60.0) rss_minute_mb_ = r.rss_mb;
  last_ = r;
  if (!csv_.is_open()) return;
  const clipmap::StreamCounters& c = r.stream;
  char row[320];
  std::snprintf(
      row, sizeof row,
      "%d,%.3f,%.3f,%.3f,%d,%d,%.1f,%.1f,%.1f,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%.1f,%.3f\n",
      frame, r.wall_s, r.frame_ms, r.update_ms, r.first_level, r.lowered ? 1 : 0, r.rss_mb,
      r.heap_mb, r.gdal_cache_mb, static_cast<unsigned long long>(c.strips_served),
      static_cast<unsigned long long>(c.bytes_read),
      static_cast<unsigned long long>(c.blocking_fills),
      static_cast<unsigned long long>(c.levels_waiting),
      static_cast<unsigned long long>(c.levels_deferred),
      static_cast<unsigned long long>(c.read_failures), static_cast<unsigned long long>(c.outages),
      c.latency_ms_max, r.ocean_ms);
  csv_ << row << std::flush;  // a row a frame as it is flown (a soak is watched with tail -f)
  if (!csv_) throw RuntimeFailure(path_->string() + ": cannot be written (--timings)");
}

std::string FlyLog::summary() const {
  if (frame_ms_.empty()) return "no frames flown\n";
  const auto frames = static_cast<int>(frame_ms_.size());
  const clipmap::StreamCounters& c = last_.stream;
  char line[2][400];
  std::snprintf(line[0], sizeof line[0],
                "%d frames in %.1f s (%.1f a second), %d with streamed levels not yet there; resident "
                "memory %.0f MiB at the end, %.0f MiB at most%s\n",
                frames, last_.wall_s, frames / std::max(last_.wall_s, 1e-9), lowered_, last_.rss_mb,
                rss_max_mb_,
                rss_minute_mb_ ? (", " + std::to_string(static_cast<int>(*rss_minute_mb_ + 0.5)) + " MiB after the first minute").c_str() : "");
  std::snprintf(line[1], sizeof line[1],
                "streaming: %llu strips (%.1f MiB) read, %llu blocking fills, %llu level updates waited "
                "for data (latency max %.0f ms), %llu put off by the budget, %llu reads failed in %llu "
                "outages\n",
                static_cast<unsigned long long>(c.strips_served), static_cast<double>(c.bytes_read) / (1 << 20),
                static_cast<unsigned long long>(c.blocking_fills), static_cast<unsigned long long>(c.levels_waiting),
                c.latency_ms_max, static_cast<unsigned long long>(c.levels_deferred),
                static_cast<unsigned long long>(c.read_failures), static_cast<unsigned long long>(c.outages));
  return std::string(line[0]) + times_line("frame", frame_ms_) + "; " + times_line("level update", update_ms_) +
         "\n" + line[1];
}

}  // namespace littoral::app
