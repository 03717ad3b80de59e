#pragma once
// The `littoral` command line. Exit codes: 0 success; 1 a failure of the machine or
// environment (no GL context, a full disk); 2 bad input (command line, scene file, data), with
// one message naming the file, key or value and what was expected. Only commands that work are
// listed: later issues add theirs (prep, fly, bench).

#include <ostream>

namespace littoral::app {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace littoral::app
