#pragma once
// The [[boat]] tables of a scene file (docs/scene-file.md, "Boats").

#include "scene/detail/toml_reader.hpp"
#include "scene/scene.hpp"

#include <filesystem>
#include <vector>

namespace littoral::detail {

// {lat_deg, lon_deg} or {x_m, y_m} from `table` (then finished), `key` of `parent` named in errors.
std::variant<GeodeticPosition, LocalPosition> read_place(TomlTableReader& table, TomlTableReader& parent,
                                                          std::string_view key);
std::vector<BoatConfig> read_boats(TomlTableReader& root, const std::filesystem::path& scene_dir);

}  // namespace littoral::detail
