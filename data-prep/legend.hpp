#pragma once
// Land-cover legends: how a classification's codes map onto the project's material classes
// (lcc/material_class.hpp). Legends ship for CORINE, ESA WorldCover, NLCD, GlobCover 2009,
// IGBP (USGS GLCC, MODIS), GLC2000 and UMD (data/legends/*.csv, compiled in); any other comes as
// a CSV file of the same format (docs/terrain-package.md):
//   # comment
//   code,name,material
//   111,Continuous urban fabric,urban_dense
// `material` is a material class name, or `none` for codes that mean "no class".

#include "lcc/material_class.hpp"

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>

namespace littoral::prep {

struct LegendEntry {
  std::string name;
  std::uint8_t material = lcc::kNoMaterial;
};

struct Legend {
  std::string name;                          // built-in name, or the CSV file's path
  std::map<std::int64_t, LegendEntry> entries;
};

std::span<const std::string_view> builtin_legend_names();

// A built-in legend by name, else a CSV file by path. Throws InputError (unknown name, with the
// closest built-in one) or DataError (file, line and what is wrong).
Legend load_legend(const std::string& name_or_file);

// Parses legend CSV text; `source` names it in errors.
Legend parse_legend(std::string_view text, const std::string& source);

}  // namespace littoral::prep
