#pragma once
// Logging: spdlog to stderr, one process-wide level. Images and data go to files, never to
// stdout, so stdout stays for what a command prints on purpose (plans, GL info).

#include <spdlog/spdlog.h>

#include <string_view>

namespace littoral::log {

// Level names as spdlog spells them: trace, debug, info, warn, error, critical, off.
// Throws InputError naming the value when the name is unknown.
void set_level(std::string_view level_name);

using spdlog::debug;
using spdlog::error;
using spdlog::info;
using spdlog::trace;
using spdlog::warn;

}  // namespace littoral::log
