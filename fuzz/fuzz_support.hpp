#pragma once
// What every fuzz target shares: the input written to a file where a reader takes a path, and
// the rule that a reader may refuse its input only with an InputError (the message naming the
// file, line or key). Anything else that escapes, a crash, a sanitizer report or a hang is a
// finding; libFuzzer reports it and keeps the input (scripts/fuzz.sh, docs/reliability.md).

#include "core/error.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace littoral::fuzz {

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A directory of this process's own under the system's temporary directory.
inline const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    auto path = std::filesystem::temp_directory_path() / ("littoral-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path;
  }();
  return dir;
}

inline std::filesystem::path write_file(const std::string& name, std::string_view bytes) {
  const auto path = work_dir() / name;
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// Runs `read`, letting only an InputError (a clean refusal) pass.
template <typename Read>
void refuse_only_cleanly(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

}  // namespace littoral::fuzz
