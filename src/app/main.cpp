#include "app/cli.hpp"

#include <csignal>
#include <iostream>

int main(int argc, char** argv) {
  // A file-size limit (`ulimit -f`, a batch system's) reached mid-write is then an error the
  // writer reports, naming the file, and the frame is dropped whole, not a process killed.
  std::signal(SIGXFSZ, SIG_IGN);
  return littoral::app::run(argc, argv, std::cout, std::cerr);
}
