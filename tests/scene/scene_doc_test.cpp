// Every key the scene reader understands is documented in docs/scene-file.md, so the
// documentation cannot fall behind the code.

#include "scene/scene_reader.hpp"
#include "support/test_paths.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace littoral {
namespace {

// "sensor[1].position.x_m" -> "sensor.position.x_m"
std::string without_indices(const std::string& key) {
  std::string plain;
  bool in_index = false;
  for (const char c : key) {
    if (c == '[') in_index = true;
    if (!in_index) plain += c;
    if (c == ']') in_index = false;
  }
  return plain;
}

TEST(SceneDocTest, EveryKeyIsDocumented) {
  std::set<std::string> keys;
  read_scene(test::source_dir() / "tests/scene/scenes/every_key.toml", keys);
  read_scene(test::source_dir() / "tests/scene/scenes/package_terrain.toml", keys);
  std::ifstream file(test::source_dir() / "docs/scene-file.md");
  ASSERT_TRUE(file) << "docs/scene-file.md is missing";
  std::stringstream text;
  text << file.rdbuf();
  const std::string documentation = text.str();
  EXPECT_GT(keys.size(), 40u);
  for (const std::string& key : keys) {
    const std::string name = "`" + without_indices(key) + "`";
    EXPECT_NE(documentation.find(name), std::string::npos) << name << " is not in docs/scene-file.md";
  }
}

}  // namespace
}  // namespace littoral
