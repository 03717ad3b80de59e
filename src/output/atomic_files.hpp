#pragma once
// All-or-nothing writing of a set of files: each file is written under a temporary name in its
// final directory and renamed into place only when every file of the set has been written.
// If anything fails (or the set is destroyed without commit()), the temporaries are removed, so
// no file is ever left half-written under its final name. Files are renamed in the order they
// were staged, so a file staged last (a frame's sidecar) in place means the others are too.

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace littoral::output {

class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  ~AtomicFileSet();

  // The temporary path to write `final_path` to. It keeps the extension (writers choose the
  // format by it) and lives in the same directory (so the rename is atomic). Threads writing
  // the files of one set may stage at the same time.
  std::filesystem::path stage(const std::filesystem::path& final_path);

  // The size of `final_path`'s staged file, once written; throws RuntimeFailure when it was
  // not staged or not written.
  std::uintmax_t staged_bytes(const std::filesystem::path& final_path) const;

  // `message` with the temporary names of staged files replaced by their final names.
  static std::string final_names(std::string message);

  // Renames every staged file into place; throws RuntimeFailure naming the file that failed.
  void commit();

 private:
  struct Entry {
    std::filesystem::path temporary;
    std::filesystem::path final_path;
  };
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
  bool committed_ = false;
};

}  // namespace littoral::output
