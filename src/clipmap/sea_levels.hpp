#pragma once
// How much sea a terrain package holds and how many clipmap levels the sea needs (the water
// layer of level_store.hpp): the levels finer than the package's cells that bring the waves'
// vertices to about a metre, and enough coarser ones to reach the horizon. Plain C++.

#include "package/package_reader.hpp"

#include <cstdint>

namespace littoral::clipmap {

// Sea cells in the package (level_store.hpp's rule, less the sea beyond the data): water-mask
// cells with terrain at most kSeaTolerance_m above the sea level (or none), and terrain more
// than that below it; counted on the finest level of at most 4 Mi cells. 0: the package holds
// no sea and a scene builds no ocean.
std::uint64_t count_sea_cells(const package::TerrainPackage& package);

// Levels finer than the package's cells of `spacing_m`: the halvings that bring the finest cell
// to at most `finest_cell_m`.
int water_levels_finer(double spacing_m, double finest_cell_m);
// Levels in all: at least the land's plus the `finer` ones, and enough for the coarsest to reach
// `reach_m` from the viewer (a sea seen to the horizon); at most 20.
int water_level_count(double spacing_m, int n, int land_levels, int finer, double reach_m);

}  // namespace littoral::clipmap
