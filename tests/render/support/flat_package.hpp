#pragma once
// Terrain packages prepared from small synthetic lon/lat GeoTIFFs (real CRS, EPSG:4326) for the
// render tests: the heights are given cell by cell, ellipsoidal, 40 m in the scene frame.

#include "core/positions.hpp"
#include "package/package_reader.hpp"

#include <string>
#include <vector>

namespace littoral::test {

// 0.001 degree cells from (lon0, lat0) at the north-west corner, rows from the north.
package::TerrainPackage flat_package(const std::string& name, const GeodeticPosition& anchor,
                                     int width, int height, std::vector<double> values,
                                     double lon0 = -3.6, double lat0 = 37.2);

}  // namespace littoral::test
