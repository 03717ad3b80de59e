#pragma once
// SIGINT and SIGTERM (Ctrl-C, `kill`, Slurm's `scancel` and time limit) while a render runs: the
// first asks the render to stop after the frames it has in hand, whose files are committed whole
// (docs/batch.md, "Stopping and resuming"); a second one, half a second or more after the first
// (sooner, it is the same request delivered twice, as `timeout` does), ends the process at once,
// as SIGKILL would: temporaries (".partial-*") may remain and a frame caught mid-rename may be partly in
// place (its sidecar, renamed last, missing: --resume renders it again), but no file is ever
// half-written under its final name. Installed
// for the lifetime of the object; the handlers before it are put back afterwards.

#include <csignal>

namespace littoral::app {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The signal received since construction, or 0.
  int received() const;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

// "SIGTERM", "SIGINT", else "a signal".
const char* signal_name(int signal);

}  // namespace littoral::app
