#include "points/gps_time.hpp"

#include "core/check.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace littoral::points {
namespace {

// Days from 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long days_from_civil(long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long>(doe) - 719468;
}

constexpr long kGpsEpochDays = 3657;  // 1980-01-06 from 1970-01-01

// UTC days from 1970 at which GPS - UTC grew by one second (IERS Bulletin C), 1981 to 2017.
constexpr std::array<long, 18> kLeapDays{
    4199, 4564, 4929, 5660, 6574, 7305, 7670, 8217, 8582,
    8947, 9496, 10043, 10592, 13149, 14245, 15522, 16617, 17167};

int leap_seconds_at(long utc_day) {
  int count = 0;
  for (const long day : kLeapDays) count += utc_day >= day ? 1 : 0;
  return count;
}

}  // namespace

std::optional<double> gps_seconds_of_utc(const std::string& utc) {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, consumed = 0;
  double second = 0.0;
  if (std::sscanf(utc.c_str(), "%4d-%2d-%2dT%2d:%2d:%lfZ%n", &year, &month, &day, &hour, &minute,
                  &second, &consumed) != 6 ||
      consumed != static_cast<int>(utc.size())) {
    return std::nullopt;
  }
  if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second < 0.0 ||
      second >= 61.0) {
    return std::nullopt;
  }
  const long days = days_from_civil(year, static_cast<unsigned>(month), static_cast<unsigned>(day));
  if (days < kGpsEpochDays) return std::nullopt;
  return static_cast<double>(days - kGpsEpochDays) * 86400.0 + hour * 3600.0 + minute * 60.0 + second +
         leap_seconds_at(days);
}

double adjusted_gps_time(const std::optional<std::string>& epoch_utc, double time_s) {
  if (!epoch_utc) return time_s;
  const std::optional<double> epoch = gps_seconds_of_utc(*epoch_utc);
  LITTORAL_CHECK(epoch.has_value(), "an epoch the scene reader checked");
  return *epoch - 1.0e9 + time_s;
}

CalendarDay utc_day_of_adjusted_gps(double adjusted_gps_s) {
  const double gps_s = adjusted_gps_s + 1.0e9;
  long day = kGpsEpochDays + static_cast<long>(std::floor(gps_s / 86400.0));
  // UTC lags GPS by the leap seconds: step back a day where that crosses midnight.
  const double seconds_of_day = gps_s - std::floor(gps_s / 86400.0) * 86400.0;
  if (seconds_of_day < leap_seconds_at(day)) --day;
  // Civil date from days (Hinnant's civil_from_days), then the day of the year.
  const long z = day + 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  const unsigned month = mp < 10 ? mp + 3 : mp - 9;
  const long year = static_cast<long>(yoe) + era * 400 + (month <= 2 ? 1 : 0);
  const int y = static_cast<int>(year);
  return {y, static_cast<int>(day - days_from_civil(y, 1, 1)) + 1};
}

}  // namespace littoral::points
