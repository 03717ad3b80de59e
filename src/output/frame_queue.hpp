#pragma once
// Frames written off the render thread (docs/design.md, "Output off the critical path"): the
// render thread submits each frame's writing as a job; writer threads drain a bounded queue, so
// the next frame renders while the last is compressed and written. Each job stages its files in
// an AtomicFileSet of its own, and the jobs commit in the order they were submitted, so the
// output directory gains whole frames, in order, exactly as when written on the render thread.
// The first job that throws stops the queue: it and every frame after it stay uncommitted (their
// temporaries removed), the frames before it are kept, and its exception (which names the file)
// comes back from the next submit() or from finish(). Memory is bounded by `depth` frames:
// submit() waits while that many jobs are queued or being written. With no writer threads a job
// runs inside submit(), on the caller's thread.

#include "output/atomic_files.hpp"

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace littoral::output {

struct FrameJob {
  std::function<void(AtomicFileSet&)> stage;  // writes the frame's files under staged names
  std::function<void()> committed;            // after its commit, in submission order (may be empty)
};

class FrameQueue {
 public:
  // `writers` threads (0: none, jobs run in submit()); `depth` >= max(writers, 1) jobs at most
  // queued or in progress.
  FrameQueue(int writers, int depth);
  ~FrameQueue();  // waits for the jobs submitted, swallowing their error (call finish() to see it)
  FrameQueue(const FrameQueue&) = delete;
  FrameQueue& operator=(const FrameQueue&) = delete;

  // Queues a frame; rethrows the error of a job that failed before.
  void submit(FrameJob job);
  // Waits until every job submitted is committed or the queue stopped; rethrows the first error.
  void finish();

 private:
  void drain();
  void run(FrameJob& job, std::size_t sequence);

  const std::size_t depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::size_t, FrameJob>> queue_;
  std::size_t submitted_ = 0, committed_ = 0, in_progress_ = 0;
  std::exception_ptr failure_;
  bool closing_ = false;
  std::vector<std::thread> writers_;
};

}  // namespace littoral::output
