#pragma once
// Reads and validates a scene file (TOML; every key documented in docs/scene-file.md).
// Validation is complete before anything else happens: unknown keys (with the closest known key
// suggested), wrong types, out-of-range or non-finite values and missing files all throw a
// SceneError naming file, line, key, value and what was expected.

#include "scene/scene.hpp"

#include <filesystem>
#include <set>
#include <string>

namespace littoral {

Scene read_scene(const std::filesystem::path& scene_file);

// As read_scene, also recording every dotted key the reader looks up (for the documentation
// test: each of them must be described in docs/scene-file.md).
Scene read_scene(const std::filesystem::path& scene_file, std::set<std::string>& keys_read);

// Names in scene files and plans (the modules' own enums have theirs: output::to_string(ImageKind),
// terrain::to_string(VerticalDatum), clipmap::to_string(LevelDrop) ...).
const char* to_string(TerrainRenderer renderer);

}  // namespace littoral
