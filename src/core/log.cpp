#include "core/log.hpp"

#include "core/check.hpp"
#include "core/error.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <string>

namespace littoral {

void throw_contract_error(const char* condition, const char* file, int line,
                          const std::string& message) {
  throw ContractError(std::string(file) + ":" + std::to_string(line) + ": check '" + condition +
                      "' failed: " + message);
}

namespace log {

void set_level(std::string_view level_name) {
  static const bool sink_installed = [] {
    auto logger = spdlog::stderr_color_mt("littoral");
    logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
    spdlog::set_default_logger(logger);
    return true;
  }();
  (void)sink_installed;
  const auto level = spdlog::level::from_str(std::string(level_name));
  if (level == spdlog::level::off && level_name != "off") {
    throw InputError("--log-level: '" + std::string(level_name) +
                     "' is not a log level; expected one of trace, debug, info, warn, error, "
                     "critical, off");
  }
  spdlog::set_level(level);
}

}  // namespace log
}  // namespace littoral
