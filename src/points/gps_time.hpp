#pragma once
// GPS time of scene time (docs/outputs.md, "Time"): GPS seconds count from 1980-01-06T00:00:00Z
// without leap seconds, so GPS = UTC + (leap seconds since 1980: 18 from 2017-01-01).
// Adjusted standard GPS time, what LAS stores with global encoding bit 0, is GPS time - 1e9 s.
// Plain C++.

#include <optional>
#include <string>

namespace littoral::points {

// Seconds of GPS time at a UTC instant "YYYY-MM-DDThh:mm:ss[.fff]Z" from 1980-01-06 on;
// nullopt for text that is not such an instant (or lies before the GPS epoch).
std::optional<double> gps_seconds_of_utc(const std::string& utc);

// The adjusted standard GPS time of scene time `time_s` for a scene whose time 0 is
// `epoch_utc` (without one: time_s itself). `epoch_utc` must parse.
double adjusted_gps_time(const std::optional<std::string>& epoch_utc, double time_s);

// The UTC calendar day (year, day of the year from 1) of an adjusted standard GPS time.
struct CalendarDay {
  int year = 0;
  int day_of_year = 0;
};
CalendarDay utc_day_of_adjusted_gps(double adjusted_gps_s);

}  // namespace littoral::points
