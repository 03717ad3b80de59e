#include "output/file_names.hpp"

#include <cstdio>

namespace littoral::output {

std::string frame_file_name(const std::string& sensor, int frame, const std::string& suffix) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%06d", frame);
  return sensor + "_" + digits + suffix;
}

}  // namespace littoral::output
