#pragma once
// parallel_for: runs body(i) for i in [0, count) on the process's threads (all hardware threads
// unless set_parallel_threads() says otherwise: `littoral --threads N`), the calling one among
// them, in contiguous chunks that the threads take in turn as they come free.
// Each index is processed exactly once and independently, so results do not depend on the
// thread count. The first exception thrown by a body is rethrown on the calling thread.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace littoral {

namespace detail {
inline std::atomic<unsigned> parallel_threads{0};  // 0: every hardware thread
inline thread_local bool serial_on_this_thread = false;
}  // namespace detail

// The threads each parallel_for uses from now on; 0 for every hardware thread.
inline void set_parallel_threads(unsigned threads) { detail::parallel_threads = threads; }
inline unsigned parallel_threads() {
  const unsigned set = detail::parallel_threads;
  return set > 0 ? set : std::max(1u, std::thread::hardware_concurrency());
}

// While one lives, parallel_for called on its thread runs there alone: for work that already runs
// beside other work on a thread of its own (a frame's points beside its images), where more
// threads would only contend for the same cores.
class SerialOnThisThread {
 public:
  SerialOnThisThread() : was_(detail::serial_on_this_thread) { detail::serial_on_this_thread = true; }
  ~SerialOnThisThread() { detail::serial_on_this_thread = was_; }
  SerialOnThisThread(const SerialOnThisThread&) = delete;
  SerialOnThisThread& operator=(const SerialOnThisThread&) = delete;

 private:
  bool was_;
};

template <typename Body>
void parallel_for(std::size_t count, Body&& body) {
  const std::size_t threads =
      std::clamp<std::size_t>(parallel_threads(), 1, std::max<std::size_t>(count, 1));
  if (threads <= 1 || detail::serial_on_this_thread) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  // Chunks of about 1/8 of a thread's share, taken in turn by whichever thread is free (the
  // calling one among them): work that is uneven across the indices (an image whose top rows
  // are sky) still keeps every thread busy to the end. After a failure no new chunk is begun.
  const std::size_t grain = std::max<std::size_t>(1, count / (8 * threads));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&] {
    try {
      for (std::size_t begin; !failed && (begin = next.fetch_add(grain)) < count;) {
        const std::size_t end = std::min(count, begin + grain);
        for (std::size_t i = begin; i < end; ++i) body(i);
      }
    } catch (...) {
      const std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> workers;
  for (std::size_t t = 1; t < threads; ++t) workers.emplace_back(work);
  work();
  for (std::thread& worker : workers) worker.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace littoral
