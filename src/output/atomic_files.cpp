#include "output/atomic_files.hpp"

#include "core/error.hpp"

#include <unistd.h>

#include <string>
#include <system_error>

namespace littoral::output {

AtomicFileSet::~AtomicFileSet() {
  if (committed_) return;
  for (const Entry& entry : entries_) {
    std::error_code ignored;
    std::filesystem::remove(entry.temporary, ignored);
  }
}

namespace {
constexpr const char* kPartialPrefix = ".partial-";  // then "<pid>-<index>-<final name>"
}  // namespace

std::filesystem::path AtomicFileSet::stage(const std::filesystem::path& final_path) {
  const std::lock_guard lock(mutex_);
  const std::string name = kPartialPrefix + std::to_string(::getpid()) + "-" +
                           std::to_string(entries_.size()) + "-" + final_path.filename().string();
  entries_.push_back({final_path.parent_path() / name, final_path});
  return entries_.back().temporary;
}

std::uintmax_t AtomicFileSet::staged_bytes(const std::filesystem::path& final_path) const {
  const std::lock_guard lock(mutex_);
  for (const Entry& entry : entries_) {
    if (entry.final_path != final_path) continue;
    std::error_code error;
    const std::uintmax_t bytes = std::filesystem::file_size(entry.temporary, error);
    if (error) throw RuntimeFailure("writing " + final_path.string() + " produced no file: " + error.message());
    return bytes;
  }
  throw RuntimeFailure(final_path.string() + " was not staged with this frame's files");
}

std::string AtomicFileSet::final_names(std::string message) {
  const std::string prefix = kPartialPrefix;
  const auto digits_then_dash = [&](std::size_t at) {  // the end of "[0-9]+-" from `at`, or npos
    const std::size_t end = message.find_first_not_of("0123456789", at);
    return end != at && end != std::string::npos && message[end] == '-' ? end + 1 : std::string::npos;
  };
  for (std::size_t at = message.find(prefix); at != std::string::npos; at = message.find(prefix, at)) {
    const std::size_t pid_end = digits_then_dash(at + prefix.size());
    const std::size_t index_end = pid_end == std::string::npos ? pid_end : digits_then_dash(pid_end);
    if (index_end == std::string::npos) {
      at += prefix.size();
      continue;
    }
    message.erase(at, index_end - at);
  }
  return message;
}

void AtomicFileSet::commit() {
  for (const Entry& entry : entries_) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(entry.temporary, error)) {
      throw RuntimeFailure("writing " + entry.final_path.string() + " produced no file");
    }
  }
  for (const Entry& entry : entries_) {
    std::error_code error;
    std::filesystem::rename(entry.temporary, entry.final_path, error);
    if (error) {
      throw RuntimeFailure("cannot move " + entry.temporary.string() + " to " +
                           entry.final_path.string() + ": " + error.message());
    }
  }
  committed_ = true;
}

}  // namespace littoral::output
