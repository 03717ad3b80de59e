#include "app/fly_log.hpp"

#include "core/error.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace littoral::app {
namespace {

// The q-quantile (nearest rank) of `values`.
double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(rank, values.size() - 1)];
}

std::string times_line(const char* name, const std::vector<double>& ms) {
  char line[160];
  std::snprintf(line, sizeof line, "%s ms: median %.1f, p99 %.1f, max %.1f", name,
                quantile(ms, 0.5), quantile(ms, 0.99), ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end()));
  return line;
}

}  // namespace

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
  csv_ << "frame,wall_s,frame_ms,update_ms,first_level,lowered,rss_mb,strips_served,bytes_read,"
          "blocking_fills,levels_waiting,levels_deferred,read_failures,outages,latency_ms_max\n";
}

void FlyLog::add(int frame, const FlyFrameRecord& r) {
  records_.push_back(r);
  if (!csv_.is_open()) return;
  const clipmap::StreamCounters& c = r.stream;
  char row[320];
  std::snprintf(row, sizeof row, "%d,%.3f,%.3f,%.3f,%d,%d,%.1f,%llu,%llu,%llu,%llu,%llu,%llu,%llu,%.1f\n", frame,
                r.wall_s, r.frame_ms, r.update_ms, r.first_level, r.lowered ? 1 : 0, r.rss_mb,
                static_cast<unsigned long long>(c.strips_served), static_cast<unsigned long long>(c.bytes_read),
                static_cast<unsigned long long>(c.blocking_fills), static_cast<unsigned long long>(c.levels_waiting),
                static_cast<unsigned long long>(c.levels_deferred), static_cast<unsigned long long>(c.read_failures),
                static_cast<unsigned long long>(c.outages), c.latency_ms_max);
  csv_ << row;
  if (!csv_) throw RuntimeFailure(path_->string() + ": cannot be written (--timings)");
}

std::string FlyLog::summary() const {
  if (records_.empty()) return "no frames flown\n";
  std::vector<double> frame_ms, update_ms;
  int lowered = 0;
  double rss_max = 0.0;
  std::optional<double> rss_minute;
  for (const FlyFrameRecord& r : records_) {
    frame_ms.push_back(r.frame_ms);
    update_ms.push_back(r.update_ms);
    lowered += r.lowered;
    rss_max = std::max(rss_max, r.rss_mb);
    if (!rss_minute && r.wall_s >= 60.0) rss_minute = r.rss_mb;
  }
  const FlyFrameRecord& last = records_.back();
  const clipmap::StreamCounters& c = last.stream;
  char line[2][400];
  std::snprintf(line[0], sizeof line[0],
                "%zu frames in %.1f s (%.1f a second), %d with streamed levels not yet there; resident "
                "memory %.0f MiB at the end, %.0f MiB at most%s\n",
                records_.size(), last.wall_s, static_cast<double>(records_.size()) / std::max(last.wall_s, 1e-9),
                lowered, last.rss_mb, rss_max,
                rss_minute ? (", " + std::to_string(static_cast<int>(*rss_minute + 0.5)) + " MiB after the first minute").c_str() : "");
  std::snprintf(line[1], sizeof line[1],
                "streaming: %llu strips (%.1f MiB) read, %llu blocking fills, %llu level updates waited "
                "for data (latency max %.0f ms), %llu put off by the budget, %llu reads failed in %llu "
                "outages\n",
                static_cast<unsigned long long>(c.strips_served), static_cast<double>(c.bytes_read) / (1 << 20),
                static_cast<unsigned long long>(c.blocking_fills), static_cast<unsigned long long>(c.levels_waiting),
                c.latency_ms_max, static_cast<unsigned long long>(c.levels_deferred),
                static_cast<unsigned long long>(c.read_failures), static_cast<unsigned long long>(c.outages));
  return std::string(line[0]) + times_line("frame", frame_ms) + "; " + times_line("level update", update_ms) +
         "\n" + line[1];
}

}  // namespace littoral::app
