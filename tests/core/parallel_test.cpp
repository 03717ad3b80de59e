#include "core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <stdexcept>
#include <thread>
#include <vector>

namespace littoral {
namespace {

// The process's thread count, restored when a test ends.
class ParallelTest : public ::testing::Test {
 protected:
  void TearDown() override { set_parallel_threads(0); }
};

TEST_F(ParallelTest, EveryIndexRunsOnceWhateverTheThreadCount) {
  for (const unsigned threads : {1u, 2u, 3u, 8u}) {
    set_parallel_threads(threads);
    std::vector<std::atomic<int>> runs(1001);
    parallel_for(runs.size(), [&](std::size_t i) { ++runs[i]; });
    for (std::size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i], 1) << "index " << i << ", " << threads << " threads";
  }
}

TEST_F(ParallelTest, ABodysExceptionReachesTheCaller) {
  set_parallel_threads(4);
  EXPECT_THROW(parallel_for(100, [](std::size_t i) {
                 if (i == 77) throw std::runtime_error("index 77");
               }),
               std::runtime_error);
}

TEST_F(ParallelTest, UnderSerialOnThisThreadEveryBodyRunsOnTheCallingThread) {
  set_parallel_threads(4);
  const auto threads_used = [] {
    std::vector<std::thread::id> ids(64);
    parallel_for(ids.size(), [&](std::size_t i) { ids[i] = std::this_thread::get_id(); });
    std::size_t other = 0;
    for (const std::thread::id id : ids) other += id != std::this_thread::get_id();
    return other;
  };
  EXPECT_GT(threads_used(), 0u);  // four threads of their own
  {
    const SerialOnThisThread serial;
    EXPECT_EQ(threads_used(), 0u);
    {
      const SerialOnThisThread nested;
    }
    EXPECT_EQ(threads_used(), 0u) << "a nested guard's end keeps the outer one";
    // Another thread is not affected.
    EXPECT_GT(std::async(std::launch::async, threads_used).get(), 0u);
  }
  EXPECT_GT(threads_used(), 0u);
}

}  // namespace
}  // namespace littoral
