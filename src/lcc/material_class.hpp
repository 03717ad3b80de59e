#pragma once
// The project's material classes: every land-cover legend maps its codes onto these, and the
// terrain package stores them (uint8) as its class layer. Their optical and thermal properties
// are the land-cover module's business; here they are identities with names.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace littoral::lcc {

enum class Material : std::uint8_t {
  kSeaWater = 1,          // sea, ocean, coastal lagoons, estuaries
  kInlandWater = 2,       // lakes, reservoirs, rivers
  kUrbanDense = 3,        // continuous urban fabric
  kUrbanSparse = 4,       // discontinuous urban fabric, villages
  kIndustrial = 5,        // industrial, commercial, ports, airports
  kRoadRail = 6,          // road and rail networks
  kBareRock = 7,          // rock, cliffs, mines, dumps
  kBareSoil = 8,          // bare soil, burnt areas, construction sites
  kSand = 9,              // beaches, dunes, sand plains
  kSnowIce = 10,          // glaciers, perpetual snow
  kCropland = 11,         // arable land, rice fields, annual crops
  kPermanentCrops = 12,   // orchards, vineyards, olive groves
  kGrassland = 13,        // pastures, natural grassland, savanna
  kShrubland = 14,        // moors, heath, sclerophyllous and transitional scrub
  kBroadleafForest = 15,
  kNeedleleafForest = 16,
  kMixedForest = 17,
  kWetland = 18,          // marshes, bogs, flooded vegetation
  kSparseVegetation = 19, // sparsely vegetated land, lichens and mosses
  kMangrove = 20,
  kUrbanGreen = 21,       // parks, sport and leisure grounds
  kVesselHull = 22,       // boats' hulls and superstructure (painted steel, GRP); no legend maps to it
  kSeaFoam = 23,          // foam on the sea (whitecaps, wakes, surf): the water pass's second class
};

// The label of a ladar return from the puffs (spray, plumes: render/puff_pass.hpp), which have no
// material row: their optics travel with each puff.
inline constexpr std::uint8_t kPuffCode = 127;

// The material that stands for "no class" in the package's class layer.
inline constexpr std::uint8_t kNoMaterial = 255;

struct MaterialInfo {
  Material material;
  std::string_view name;         // snake_case identifier used in legend files
  std::string_view description;
  bool water;                    // the ocean may draw here
};

std::span<const MaterialInfo> materials();
std::optional<Material> material_from_name(std::string_view name);
const MaterialInfo& material_info(Material material);
// Whether the ocean may draw on the class; false for codes without an entry (boats' parts, lcc).
bool is_water(Material material);

}  // namespace littoral::lcc
