// The flight's log: one CSV row a frame with the streamer's counters, and a summary whose
// medians, 99th percentiles and maxima are those of the frames given.

#include "app/fly_log.hpp"
#include "core/error.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <vector>

namespace littoral::app {
namespace {

using ::testing::HasSubstr;

TEST(FlyLogTest, RowsAndSummary) {
  const auto csv = test::fresh_output_dir("fly_log") / "flight.csv";
  {
    FlyLog log(csv);
    for (int k = 0; k < 101; ++k) {
      FlyFrameRecord r;
      r.wall_s = 0.7 * k;   // 70 s: the memory after the first minute is frame 86's
      r.frame_ms = k == 100 ? 500.0 : 10.0 + k % 3;
      r.update_ms = 1.0;
      r.lowered = k < 4;
      r.rss_mb = k >= 86 ? 210.0 : 200.0;
      r.stream.strips_served = static_cast<std::uint64_t>(k);
      r.stream.read_failures = k > 50 ? 2 : 0;
      r.stream.outages = k > 50 ? 1 : 0;
      log.add(k, r);
    }
    const std::string summary = log.summary();
    EXPECT_THAT(summary, HasSubstr("101 frames in 70.0 s"));
    EXPECT_THAT(summary, HasSubstr("4 with streamed levels not yet there"));
    EXPECT_THAT(summary, HasSubstr("210 MiB at the end, 210 MiB at most, 210 MiB after the first minute"));
    EXPECT_THAT(summary, HasSubstr("frame ms: median 11.0, p99 12.0, max 500.0"));
    EXPECT_THAT(summary, HasSubstr("100 strips"));
    EXPECT_THAT(summary, HasSubstr("2 reads failed in 1 outages"));
  }
  std::ifstream file(csv);
  std::string line;
  int rows = 0;
  std::getline(file, line);
  EXPECT_THAT(line, HasSubstr("frame,wall_s,frame_ms,update_ms"));
  EXPECT_THAT(line, HasSubstr("rss_mb,heap_mb,gdal_cache_mb"));
  EXPECT_THAT(line, HasSubstr("latency_ms_max,ocean_ms"));
  while (std::getline(file, line)) ++rows;
  EXPECT_EQ(rows, 101);
  EXPECT_GT(resident_mb(), 1.0);
#ifndef __SANITIZE_ADDRESS__   // AddressSanitizer's allocator is not malloc's: mallinfo2 misses it
  {
    const double before = heap_mb();
    std::vector<char> block(8 << 20, 1);   // a mapped chunk: malloc hands it out whole
    EXPECT_GT(heap_mb(), before + 7.9);
    EXPECT_LT(heap_mb(), resident_mb() + 1.0);
  }
#endif
  EXPECT_THROW(FlyLog(std::filesystem::path("/nonexistent/dir/flight.csv")), InputError);
}

}  // namespace
}  // namespace littoral::app
