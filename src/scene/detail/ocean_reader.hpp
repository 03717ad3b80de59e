#pragma once
// The [ocean] table of a scene file (docs/scene-file.md, "Ocean").

#include "scene/detail/toml_reader.hpp"
#include "scene/scene.hpp"

namespace littoral::detail {

inline constexpr std::array<std::string_view, 4> kOceanSpectrumNames{
    "jonswap", "pierson_moskowitz", "phillips", "tma"};

OceanSceneConfig read_ocean(TomlTableReader& table);

}  // namespace littoral::detail
