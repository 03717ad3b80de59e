#pragma once
// The [[boat]] tables of a scene file (docs/scene-file.md, "Boats").

#include "scene/detail/toml_reader.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <vector>

namespace littoral::detail {

std::vector<BoatConfig> read_boats(TomlTableReader& root, const std::filesystem::path& scene_dir);

}  // namespace littoral::detail
