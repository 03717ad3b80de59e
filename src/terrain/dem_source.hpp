#pragma once
// Where a DEM's heights come from and how they are brought into the scene frame: the raster,
// its band and CRS, the vertical datum of its heights, and the grid they are warped onto
// (dem_reader.hpp). Plain data.

#include "core/positions.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace littoral::terrain {

enum class VerticalDatum { kEllipsoid, kEgm96 };
enum class Resampling { kNearest, kBilinear, kCubic };

// The names in scene files, plans and sidecars, in enumerator order.
inline constexpr std::array<std::string_view, 2> kVerticalDatumNames{"ellipsoid", "egm96"};
inline constexpr std::array<std::string_view, 3> kResamplingNames{"nearest", "bilinear", "cubic"};
inline const char* to_string(VerticalDatum datum) {
  return kVerticalDatumNames[static_cast<std::size_t>(datum)].data();
}
inline const char* to_string(Resampling resampling) {
  return kResamplingNames[static_cast<std::size_t>(resampling)].data();
}

struct DemSource {
  std::string dem;                      // absolute path, or a GDAL virtual path (/vsi...)
  int band = 1;                         // 1-based raster band holding elevation
  std::optional<std::string> src_srs;   // CRS of the DEM when the file has none or a wrong one
  VerticalDatum vertical_datum = VerticalDatum::kEllipsoid;
  double height_offset_m = 0.0;         // added to every height after the datum conversion
  std::optional<double> resolution_m;   // grid spacing in the scene frame; default: native
  Resampling resampling = Resampling::kBilinear;
  std::optional<LocalWindow> window;    // default: the DEM's whole footprint
};

}  // namespace littoral::terrain
