#include "core/parallel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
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
    for (std::size_t i = 0; i < runs.size(); ++i)
      ASSERT_EQ(runs[i], 1) << "index " << i << ", " << threads << " threads";
  }
}

TEST_F(ParallelTest, ABodysExceptionReachesTheCaller) {
  set_parallel_threads(4);
  EXPECT_THROW(parallel_for(100,
                            [](std::size_t i) {
                              if (i == 77) throw std::runtime_error("index 77");
                            }),
               std::runtime_error);
}

// Which threads ran the bodies of a parallel_for of 32 bodies of 2 ms each (long enough that
// the threads it starts take some of them): how many ran elsewhere than the calling thread.
std::size_t bodies_run_elsewhere() {
  std::vector<std::thread::id> ids(32);
  parallel_for(ids.size(), [&](std::size_t i) {
    ids[i] = std::this_thread::get_id();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  });
  return static_cast<std::size_t>(std::count_if(
      ids.begin(), ids.end(), [](std::thread::id id) { return id != std::this_thread::get_id(); }));
}

TEST_F(ParallelTest, UnevenWorkIsSharedAndTheCallingThreadTakesPart) {
  set_parallel_threads(2);
  const std::size_t elsewhere = bodies_run_elsewhere();
  EXPECT_GT(elsewhere, 0u);
  EXPECT_LT(elsewhere, 32u);
  // The first half's bodies cost nothing, the second half's 2 ms each: contiguous halves would
  // leave one thread idle; chunks taken in turn share the slow ones.
  std::vector<std::thread::id> ids(64);
  parallel_for(ids.size(), [&](std::size_t i) {
    ids[i] = std::this_thread::get_id();
    if (i >= 32) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  });
  const auto slow_on_caller = std::count(ids.begin() + 32, ids.end(), std::this_thread::get_id());
  EXPECT_GT(slow_on_caller, 0);
  EXPECT_LT(slow_on_caller, 32);
}

TEST_F(ParallelTest, UnderSerialOnThisThreadEveryBodyRunsOnTheCallingThread) {
  set_parallel_threads(4);
  {
    const SerialOnThisThread serial;
    EXPECT_EQ(bodies_run_elsewhere(), 0u);
    { const SerialOnThisThread nested; }
    EXPECT_EQ(bodies_run_elsewhere(), 0u) << "a nested guard's end keeps the outer one";
    // Another thread is not affected.
    EXPECT_GT(std::async(std::launch::async, bodies_run_elsewhere).get(), 0u);
  }
  EXPECT_GT(bodies_run_elsewhere(), 0u);
}

}  // namespace
}  // namespace littoral
