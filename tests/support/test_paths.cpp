#include "support/test_paths.hpp"

#include <fstream>

#include <gtest/gtest.h>

namespace littoral::test {

std::filesystem::path source_dir() { return LITTORAL_SOURCE_DIR; }

std::filesystem::path data_dir() { return source_dir() / "data"; }

std::filesystem::path output_dir(const std::string& name) {
  const std::filesystem::path directory = std::filesystem::path(LITTORAL_TEST_OUTPUT_DIR) / name;
  std::filesystem::create_directories(directory);
  return directory;
}

std::filesystem::path fresh_output_dir(const std::string& name) {
  const std::filesystem::path directory = std::filesystem::path(LITTORAL_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory;
}

std::filesystem::path write_text_file(const std::string& directory, const std::string& name,
                                      const std::string& text) {
  // One directory per test: CTest runs the tests of one suite in parallel processes, and a
  // shared directory made fresh by one would lose the file another has just written.
  std::string owner = "outside-a-test";
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    owner = std::string(info->test_suite_name()) + "." + info->name();
    for (char& c : owner) {
      if (c == '/') c = '_';  // parameterised names
    }
  }
  const std::filesystem::path path = fresh_output_dir(directory + "/" + owner) / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace littoral::test
