// The tabulated atmosphere CSV (radiometry/atmosphere.hpp, docs/scene-file.md) on any bytes,
// and lookups in an accepted table, inside its axes and beyond them.
#include "fuzz_support.hpp"
#include "radiometry/atmosphere.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = littoral::fuzz::write_file("atmosphere.csv", littoral::fuzz::text_of(data, size));
  littoral::fuzz::refuse_only_cleanly([&] {
    const auto table = littoral::radiometry::AtmosphereTable::read_csv(path);
    for (const double scale : {-1.0, 0.0, 0.5, 2.0}) {
      (void)table.at(scale * table.sensor_altitudes().back(), scale * table.target_altitudes().back(),
                     scale * table.slant_ranges().back());
    }
  });
  return 0;
}
