#pragma once
// The ASPRS classes (LAS 1.4 R15, table 17) of littoral's material codes
// (lcc/material_class.hpp; boats' parts from lcc::kFirstExtraMaterial): water 9, bare ground 2,
// low / medium / high vegetation 3 / 4 / 5, building 6 (the dense and sparse urban fabric and
// industrial land, whose returns are mostly roofs), road surface 11, boats in the user class 64,
// a false alarm (noise with no surface behind it) and a return from spray or a plume
// (lcc::kPuffCode) high noise 18, anything else unclassified 1.
// Plain C++.

#include <cstdint>
#include <string>

namespace littoral::points {

inline constexpr std::uint8_t kClassUnclassified = 1;
inline constexpr std::uint8_t kClassVessel = 64;
inline constexpr std::uint8_t kClassHighNoise = 18;

// `material` NaN or out of [0, 255] (no surface): high noise.
std::uint8_t asprs_class(float material);

// The mapping as CSV ("material_code,material,asprs_class,asprs_name"), every land-cover class
// and the boats' codes on one line, for the files that carry it.
std::string classification_table();

}  // namespace littoral::points
