#pragma once
// The [sensor.ladar] table of a scene file (docs/scene-file.md, "Flash ladar").

#include "scene/detail/toml_reader.hpp"
#include "scene/scene.hpp"

#include <filesystem>

namespace littoral::detail {

// `fov_x_deg` is the sensor's, for the default beam width and its check.
LadarConfig read_ladar(TomlTableReader& table, const std::filesystem::path& scene_dir,
                       double fov_x_deg);

}  // namespace littoral::detail
