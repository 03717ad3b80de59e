#include "points/classification.hpp"

#include "lcc/material_class.hpp"
#include "lcc/material_table.hpp"

#include <array>
#include <cmath>

namespace littoral::points {
namespace {

using lcc::Material;

std::uint8_t class_of(Material m) {
  switch (m) {
    case Material::kSeaWater:
    case Material::kInlandWater:
    case Material::kSeaFoam: return 9;
    case Material::kUrbanDense:
    case Material::kUrbanSparse:
    case Material::kIndustrial: return 6;
    case Material::kRoadRail: return 11;
    case Material::kBareRock:
    case Material::kBareSoil:
    case Material::kSand:
    case Material::kSnowIce: return 2;
    case Material::kCropland:
    case Material::kGrassland:
    case Material::kWetland:
    case Material::kSparseVegetation:
    case Material::kUrbanGreen: return 3;
    case Material::kPermanentCrops:
    case Material::kShrubland: return 4;
    case Material::kBroadleafForest:
    case Material::kNeedleleafForest:
    case Material::kMixedForest:
    case Material::kMangrove: return 5;
    case Material::kVesselHull: return kClassVessel;
  }
  return kClassUnclassified;
}

const char* asprs_name(std::uint8_t c) {
  switch (c) {
    case 2: return "ground";
    case 3: return "low vegetation";
    case 4: return "medium vegetation";
    case 5: return "high vegetation";
    case 6: return "building";
    case 9: return "water";
    case 11: return "road surface";
    case 18: return "high noise";
    case kClassVessel: return "vessel (user class)";
    default: return "unclassified";
  }
}

}  // namespace

std::uint8_t asprs_class(float material) {
  static const std::array<std::uint8_t, 256> table = [] {
    std::array<std::uint8_t, 256> t;
    t.fill(kClassUnclassified);
    for (int code = lcc::kFirstExtraMaterial; code <= lcc::kLastExtraMaterial; ++code) {
      t[static_cast<std::size_t>(code)] = kClassVessel;
    }
    for (const lcc::MaterialInfo& info : lcc::materials()) t[static_cast<std::size_t>(info.material)] = class_of(info.material);
    t[lcc::kPuffCode] = kClassHighNoise;
    return t;
  }();
  if (!(material >= 0.0f && material <= 255.0f)) return kClassHighNoise;
  return table[static_cast<std::size_t>(material + 0.5f)];  // the nearest code
}

std::string classification_table() {
  std::string csv = "material_code,material,asprs_class,asprs_name\n";
  for (const lcc::MaterialInfo& info : lcc::materials()) {
    const std::uint8_t c = class_of(info.material);
    csv += std::to_string(static_cast<int>(info.material)) + ',' + std::string(info.name) + ',' +
           std::to_string(c) + ',' + asprs_name(c) + '\n';
  }
  csv += std::to_string(lcc::kFirstExtraMaterial) + '-' + std::to_string(lcc::kLastExtraMaterial) +
         ",boat parts," + std::to_string(kClassVessel) + ',' + asprs_name(kClassVessel) + '\n';
  csv += std::to_string(lcc::kPuffCode) + ",spray or plume," + std::to_string(kClassHighNoise) + ",high noise\n";
  csv += "none,no surface (false alarm)," + std::to_string(kClassHighNoise) + ",high noise\n";
  csv += "other,no land-cover class," + std::to_string(kClassUnclassified) + ",unclassified\n";
  return csv;
}

}  // namespace littoral::points
