// Frames written off the render thread (output/frame_queue.hpp): jobs commit in the order they
// were submitted whatever order their writers finish in; a failing job keeps the frames before
// it, leaves no file of its own or of the frames after it (no temporaries either) and its error
// comes back to the caller; no more than `depth` frames are ever held; without writer threads a
// job runs on the caller's thread.

#include "output/frame_queue.hpp"

#include "core/error.hpp"
#include "support/test_paths.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <numeric>
#include <thread>

namespace littoral::output {
namespace {

using ::testing::HasSubstr;

// A job writing frame_K.txt, its writer taking longer for the earlier frames (so that, with
// several writers, later frames finish staging first).
FrameJob frame_job(const std::filesystem::path& dir, int k, std::vector<int>& order, std::mutex& mutex) {
  FrameJob job;
  job.stage = [dir, k](AtomicFileSet& files) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2 * (8 - k % 8)));
    std::ofstream(files.stage(dir / ("frame_" + std::to_string(k) + ".txt"))) << k;
  };
  job.committed = [&order, &mutex, k] {
    const std::lock_guard lock(mutex);
    order.push_back(k);
  };
  return job;
}

std::vector<std::string> names_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(FrameQueueTest, FramesCommitInSubmissionOrder) {
  for (const int writers : {0, 1, 3}) {
    const auto dir = test::fresh_output_dir("frame_queue_order_" + std::to_string(writers));
    std::vector<int> order;
    std::mutex mutex;
    FrameQueue queue(writers, std::max(writers, 1) + 1);
    for (int k = 0; k < 12; ++k) queue.submit(frame_job(dir, k, order, mutex));
    queue.finish();
    std::vector<int> expected(12);
    std::iota(expected.begin(), expected.end(), 0);
    EXPECT_EQ(order, expected) << writers << " writers";
    EXPECT_EQ(names_in(dir).size(), 12u);
  }
}

TEST(FrameQueueTest, AFailingFrameKeepsTheFramesBeforeItAndNothingAfter) {
  for (const int writers : {0, 2}) {
    const auto dir = test::fresh_output_dir("frame_queue_failure_" + std::to_string(writers));
    std::vector<int> order;
    std::mutex mutex;
    FrameQueue queue(writers, 3);
    const auto submit_all = [&] {
      for (int k = 0; k < 10; ++k) {
        FrameJob job = frame_job(dir, k, order, mutex);
        if (k == 4) {
          job.stage = [dir](AtomicFileSet& files) {
            std::ofstream(files.stage(dir / "frame_4.txt")) << "half";
            throw RuntimeFailure("cannot write " + (dir / "frame_4.exr").string() + ": disk full");
          };
        }
        queue.submit(std::move(job));
      }
      queue.finish();
    };
    try {
      submit_all();
      ADD_FAILURE() << "no error reported";
    } catch (const RuntimeFailure& e) {
      EXPECT_THAT(e.what(), HasSubstr("frame_4.exr: disk full"));
    }
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3})) << writers << " writers";
    EXPECT_EQ(names_in(dir), (std::vector<std::string>{"frame_0.txt", "frame_1.txt", "frame_2.txt", "frame_3.txt"}))
        << writers << " writers: no later frame and no temporary";
  }
}

TEST(FrameQueueTest, NoMoreThanDepthFramesAreHeld) {
  const auto dir = test::fresh_output_dir("frame_queue_depth");
  std::atomic<int> held{0}, most{0};
  FrameQueue queue(2, 3);
  for (int k = 0; k < 20; ++k) {
    const int now = ++held;  // submitted, not yet committed
    most = std::max(most.load(), now);
    FrameJob job;
    job.stage = [](AtomicFileSet&) { std::this_thread::sleep_for(std::chrono::milliseconds(3)); };
    job.committed = [&held] { --held; };
    queue.submit(std::move(job));
  }
  queue.finish();
  EXPECT_LE(most.load(), 3 + 1);  // the queue's three and the one being submitted
  EXPECT_EQ(held.load(), 0);
}

TEST(FrameQueueTest, WithoutWritersAJobRunsOnTheCallersThread) {
  FrameQueue queue(0, 1);
  std::thread::id ran_on;
  FrameJob job;
  job.stage = [&ran_on](AtomicFileSet&) { ran_on = std::this_thread::get_id(); };
  queue.submit(std::move(job));
  EXPECT_EQ(ran_on, std::this_thread::get_id());
  EXPECT_THROW(FrameQueue(2, 1), std::logic_error);
}

}  // namespace
}  // namespace littoral::output
