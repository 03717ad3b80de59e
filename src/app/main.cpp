#include "app/cli.hpp"

#include <malloc.h>

#include <csignal>
#include <iostream>

int main(int argc, char** argv) {
  // A file-size limit (`ulimit -f`, a batch system's) reached mid-write is then an error the
  // writer reports, naming the file, and the frame is dropped whole, not a process killed.
  std::signal(SIGXFSZ, SIG_IGN);
  // Fixed malloc thresholds: below 32 MiB from the heap, freed memory kept up to 256 MiB. With
  // glibc's moving ones, a frame's buffers of a few hundred kilobytes went back to the kernel and
  // were faulted in again whenever the program's own allocations happened to leave the threshold
  // low: the coastal flight took 2.6 or 3.8 s for the same frames depending on which
  // allocations came first (three times the page faults), and 2.6 s with these fixed.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  return littoral::app::run(argc, argv, std::cout, std::cerr);
}
