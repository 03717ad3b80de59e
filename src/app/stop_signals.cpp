#include "app/stop_signals.hpp"

#include <time.h>

#include <atomic>

namespace littoral::app {
namespace {

std::atomic<int> received_signal{0};
std::atomic<long long> first_signal_ns{0};
static_assert(std::atomic<int>::is_always_lock_free, "set from a signal handler");
static_assert(std::atomic<long long>::is_always_lock_free, "set from a signal handler");

// A second signal this soon after the first is the same request delivered twice (`timeout`
// signals the command and then its process group), not someone insisting.
constexpr long long kSameRequestNs = 500'000'000;

long long monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
  return static_cast<long long>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

extern "C" void on_stop_signal(int signal) {
  const long long now = monotonic_ns();
  long long unset = 0;
  first_signal_ns.compare_exchange_strong(unset, now);  // the time first, should a signal nest here
  int none = 0;
  if (received_signal.compare_exchange_strong(none, signal)) return;
  if (now - first_signal_ns < kSameRequestNs) return;
  std::signal(signal, SIG_DFL);  // the second: stop now
  std::raise(signal);
}

}  // namespace

StopSignals::StopSignals() {
  received_signal = 0;
  first_signal_ns = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // reads and writes in flight carry on
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

int StopSignals::received() const { return received_signal; }

const char* signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "a signal";
  }
}

}  // namespace littoral::app
