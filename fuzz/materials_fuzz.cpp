// The material table CSV (lcc/material_table.hpp, data/materials/README.md) on any bytes, and
// what a frame takes from an accepted table: each class's attributes in the three bands.
#include "fuzz_support.hpp"
#include "lcc/material_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  littoral::fuzz::refuse_only_cleanly([&] {
    const auto table = littoral::lcc::MaterialTable::parse(littoral::fuzz::text_of(data, size), "materials.csv");
    for (const auto& band : {littoral::radiometry::mwir_band(), littoral::radiometry::lwir_band()}) {
      (void)littoral::lcc::band_attributes(table, band, 35.0);
    }
  });
  return 0;
}
