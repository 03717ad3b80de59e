#pragma once
// Where tests find the repository's data and write their own files.

#include <filesystem>
#include <string>

namespace littoral::test {

std::filesystem::path source_dir();
std::filesystem::path data_dir();  // the repository's data/
// A directory under the build tree, created if missing, kept as it is.
std::filesystem::path output_dir(const std::string& name);
// A fresh, empty directory under the build tree for one test.
std::filesystem::path fresh_output_dir(const std::string& name);
// Writes `text` to a file under a fresh directory of the running test's own and returns
// its path.
std::filesystem::path write_text_file(const std::string& directory, const std::string& name,
                                      const std::string& text);

}  // namespace littoral::test
