#include "render/support/flat_package.hpp"

#include "data-prep/prep.hpp"
#include "support/test_paths.hpp"
#include "terrain/raster_fixtures.hpp"

namespace littoral::test {

package::TerrainPackage flat_package(const std::string& name, const GeodeticPosition& anchor,
                                     int width, int height, std::vector<double> values,
                                     double lon0, double lat0) {
  const std::filesystem::path dir = fresh_output_dir(name);
  const RasterSpec spec{width, height, {lon0, 0.001, 0.0, lat0, 0.0, -0.001}, "EPSG:4326",
                        GDT_Float32, -9999.0, 1.0, 0.0, "m"};
  write_geotiff(dir / "dem.tif", spec, std::move(values));
  prep::PrepOptions options;
  options.dems = {(dir / "dem.tif").string()};
  options.anchor = anchor;
  options.vertical_datum = "ellipsoid";
  options.resolution_m = 40.0;
  options.out = dir / "package";
  prep::Progress quiet(false);
  prep::run_prep(options, quiet);
  return package::TerrainPackage::open(options.out.string());
}

}  // namespace littoral::test
