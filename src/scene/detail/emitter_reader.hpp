#pragma once
// The particle emitters of a scene file (docs/scene-file.md, "[[boat.plume]]" and "[[emitter]]"):
// what they launch and what each puff is for every sensor.

#include "scene/detail/toml_reader.hpp"
#include "scene/scene.hpp"

#include <vector>

namespace littoral::detail {

// A [[boat.plume]] table: body-frame x_m, y_m, z_m and the launch keys.
emitters::EmitterConfig read_plume(TomlTableReader& table, std::size_t index);
// The [[emitter]] tables: a position table and height_m, start_s and duration_s, the launch keys.
std::vector<FreeEmitterConfig> read_free_emitters(TomlTableReader& root);

}  // namespace littoral::detail
