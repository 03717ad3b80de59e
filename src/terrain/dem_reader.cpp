#include "terrain/dem_reader.hpp"

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/scene_reader.hpp"
#include "terrain/detail/gdal_support.hpp"
#include "terrain/geoid.hpp"

#include <gdal_utils.h>
#include <gdalwarper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace littoral::terrain {
namespace {

using detail::DatasetPtr;
using detail::GdalErrorCapture;

using TransformPtr = std::unique_ptr<OGRCoordinateTransformation>;

OGRSpatialReference source_srs(GDALDataset& dataset, const TerrainConfig& terrain) {
  if (terrain.src_srs) return detail::traditional_srs(*terrain.src_srs, terrain.dem, "src_srs");
  const OGRSpatialReference* srs = dataset.GetSpatialRef();
  if (!srs || srs->IsEmpty()) {
    throw DataError(terrain.dem,
                    "has no coordinate reference system; set terrain.src_srs in the scene file "
                    "to the CRS of its coordinates (for example \"EPSG:4326\" for longitude and "
                    "latitude in degrees)");
  }
  OGRSpatialReference copy(*srs);
  copy.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return copy;
}

TransformPtr make_transform(const OGRSpatialReference& from, const OGRSpatialReference& to,
                            const std::string& path) {
  GdalErrorCapture errors;
  TransformPtr transform(OGRCreateCoordinateTransformation(&from, &to));
  if (!transform) {
    throw DataError(path, "no transformation between its CRS and the scene frame: " +
                              errors.text());
  }
  return transform;
}

// Metres per unit of a vertical unit name, as GDAL drivers spell them.
std::optional<double> metres_per_unit(std::string unit) {
  std::transform(unit.begin(), unit.end(), unit.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (unit.empty() || unit == "m" || unit == "metre" || unit == "metres" || unit == "meter" ||
      unit == "meters") {
    return 1.0;
  }
  if (unit == "km" || unit == "kilometre" || unit == "kilometres" || unit == "kilometer" ||
      unit == "kilometers") {
    return 1000.0;
  }
  if (unit == "ft" || unit == "foot" || unit == "feet") return 0.3048;
  if (unit == "us-ft" || unit == "ftus" || unit == "us survey foot") return 1200.0 / 3937.0;
  return std::nullopt;
}

// Map-frame position of source pixel coordinates (column, row; 0,0 = outer corner).
std::array<double, 2> pixel_to_map(const std::array<double, 6>& geotransform,
                                   const TransformPtr& to_map, double column, double row,
                                   const std::string& path) {
  double x = geotransform[0] + column * geotransform[1] + row * geotransform[2];
  double y = geotransform[3] + column * geotransform[4] + row * geotransform[5];
  if (!to_map->Transform(1, &x, &y)) {
    throw DataError(path, "pixel (" + std::to_string(column) + ", " + std::to_string(row) +
                              ") cannot be transformed into the scene frame");
  }
  return {x, y};
}

LocalWindow raster_footprint(const std::array<double, 6>& gt, const TransformPtr& to_map,
                             int width, int height, const std::string& path) {
  constexpr int kSamplesPerEdge = 32;
  LocalWindow box{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  auto include = [&](double column, double row) {
    const auto [x, y] = pixel_to_map(gt, to_map, column, row, path);
    box.x_min_m = std::min(box.x_min_m, x);
    box.y_min_m = std::min(box.y_min_m, y);
    box.x_max_m = std::max(box.x_max_m, x);
    box.y_max_m = std::max(box.y_max_m, y);
  };
  for (int i = 0; i <= kSamplesPerEdge; ++i) {
    const double t = static_cast<double>(i) / kSamplesPerEdge;
    include(t * width, 0.0);
    include(t * width, height);
    include(0.0, t * height);
    include(width, t * height);
  }
  return box;
}

// Pixel size in the map frame at the source pixel nearest the anchor (the raster centre when the
// anchor lies outside it): the square root of the mapped pixel's area.
double native_resolution(GDALDataset& dataset, const std::array<double, 6>& gt,
                         const OGRSpatialReference& src, const OGRSpatialReference& map,
                         const TransformPtr& to_map, const std::string& path) {
  const int width = dataset.GetRasterXSize(), height = dataset.GetRasterYSize();
  const TransformPtr to_source = make_transform(map, src, path);
  double x = 0.0, y = 0.0;
  double column = 0.5 * width, row = 0.5 * height;
  if (to_source->Transform(1, &x, &y)) {
    std::array<double, 6> inverse{};
    if (GDALInvGeoTransform(const_cast<double*>(gt.data()), inverse.data())) {
      const double c = inverse[0] + x * inverse[1] + y * inverse[2];
      const double r = inverse[3] + x * inverse[4] + y * inverse[5];
      if (c >= 0 && r >= 0 && c < width && r < height) {
        column = std::floor(c);
        row = std::floor(r);
      }
    }
  }
  const auto origin = pixel_to_map(gt, to_map, column, row, path);
  const auto right = pixel_to_map(gt, to_map, column + 1, row, path);
  const auto down = pixel_to_map(gt, to_map, column, row + 1, path);
  const double area = std::abs((right[0] - origin[0]) * (down[1] - origin[1]) -
                               (right[1] - origin[1]) * (down[0] - origin[0]));
  return std::sqrt(area);
}

void plan_grid(DemInfo& info, const TerrainConfig& terrain) {
  info.spacing_m = terrain.resolution_m.value_or(info.native_resolution_m);
  info.window = terrain.window.value_or(info.footprint);
  const double width_m = info.window.x_max_m - info.window.x_min_m;
  const double height_m = info.window.y_max_m - info.window.y_min_m;
  // Whole cells from the window's north-west corner, covering the window.
  const double columns = std::ceil(width_m / info.spacing_m - 1e-9);
  const double rows = std::ceil(height_m / info.spacing_m - 1e-9);
  if (columns * rows > static_cast<double>(kMaxGridNodes) || columns > 1e6 || rows > 1e6) {
    throw DataError(info.path, "the terrain grid would be " + std::to_string(columns) + " x " +
                                   std::to_string(rows) + " nodes at " +
                                   std::to_string(info.spacing_m) +
                                   " m, over the reference renderer's limit of " +
                                   std::to_string(kMaxGridNodes) +
                                   " nodes; raise terrain.resolution_m or shrink terrain.window");
  }
  info.grid_width = std::max(1, static_cast<int>(columns));
  info.grid_height = std::max(1, static_cast<int>(rows));
  info.window.x_max_m = info.window.x_min_m + info.grid_width * info.spacing_m;
  info.window.y_min_m = info.window.y_max_m - info.grid_height * info.spacing_m;
}

DemInfo probe(GDALDataset& dataset, const TerrainConfig& terrain, const geo::SceneFrame& frame) {
  DemInfo info;
  info.path = terrain.dem;
  info.width_px = dataset.GetRasterXSize();
  info.height_px = dataset.GetRasterYSize();
  info.band_count = dataset.GetRasterCount();
  if (terrain.band > info.band_count) {
    throw DataError(terrain.dem, "has " + std::to_string(info.band_count) +
                                     " band(s); terrain.band = " + std::to_string(terrain.band) +
                                     " does not exist");
  }
  GDALRasterBand& band = *dataset.GetRasterBand(terrain.band);
  info.data_type = GDALGetDataTypeName(band.GetRasterDataType());
  int has_nodata = 0;
  const double nodata = band.GetNoDataValue(&has_nodata);
  if (has_nodata) info.nodata = nodata;
  info.scale = band.GetScale();
  info.offset = band.GetOffset();
  info.unit = band.GetUnitType();
  const auto factor = metres_per_unit(info.unit);
  if (!factor) {
    throw DataError(terrain.dem, "band " + std::to_string(terrain.band) + " has unit '" +
                                     info.unit + "'; expected metres, kilometres or feet");
  }
  info.metres_per_unit = *factor;

  std::array<double, 6> gt{};
  if (dataset.GetGeoTransform(gt.data()) != CE_None) {
    throw DataError(terrain.dem, "has no geotransform (pixel-to-coordinate mapping)");
  }
  const OGRSpatialReference src = source_srs(dataset, terrain);
  const char* name = src.GetName();
  info.crs_name = name ? name : "unnamed";
  const OGRSpatialReference map = detail::traditional_srs(frame.proj_definition(), terrain.dem,
                                                          "scene frame");
  const TransformPtr to_map = make_transform(src, map, terrain.dem);
  info.footprint = raster_footprint(gt, to_map, info.width_px, info.height_px, terrain.dem);
  info.native_resolution_m = native_resolution(dataset, gt, src, map, to_map, terrain.dem);
  plan_grid(info, terrain);
  return info;
}

// Warps the chosen band into the grid described by `info`, raw values, NaN for nodata.
DatasetPtr warp(GDALDataset& dataset, const DemInfo& info, const TerrainConfig& terrain,
                const geo::SceneFrame& frame) {
  GdalErrorCapture errors;
  // Select the band (and override the CRS) through a virtual dataset, then warp it.
  std::vector<std::string> translate_args = {"-of", "VRT", "-b", std::to_string(terrain.band)};
  if (terrain.src_srs) {
    translate_args.insert(translate_args.end(), {"-a_srs", *terrain.src_srs});
  }
  auto to_argv = [](std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    return argv;
  };
  auto translate_argv = to_argv(translate_args);
  GDALTranslateOptions* translate_options = GDALTranslateOptionsNew(translate_argv.data(), nullptr);
  DatasetPtr selected(GDALDataset::FromHandle(
      GDALTranslate("", GDALDataset::ToHandle(&dataset), translate_options, nullptr)));
  GDALTranslateOptionsFree(translate_options);
  if (!selected) throw DataError(terrain.dem, "band selection failed: " + errors.text());

  const char* resampling = to_string(terrain.resampling);
  std::vector<std::string> warp_args = {
      "-of", "MEM", "-ot", "Float32", "-t_srs", frame.proj_definition(),
      "-te", std::to_string(info.window.x_min_m), std::to_string(info.window.y_min_m),
      std::to_string(info.window.x_max_m), std::to_string(info.window.y_max_m),
      "-ts", std::to_string(info.grid_width), std::to_string(info.grid_height),
      "-r", resampling, "-et", "0", "-dstnodata", "nan", "-wo", "NUM_THREADS=ALL_CPUS"};
  auto warp_argv = to_argv(warp_args);
  GDALWarpAppOptions* warp_options = GDALWarpAppOptionsNew(warp_argv.data(), nullptr);
  GDALDatasetH source = GDALDataset::ToHandle(selected.get());
  int usage_error = 0;
  DatasetPtr warped(GDALDataset::FromHandle(
      GDALWarp("", nullptr, 1, &source, warp_options, &usage_error)));
  GDALWarpAppOptionsFree(warp_options);
  if (!warped) throw DataError(terrain.dem, "warp into the scene frame failed: " + errors.text());
  return warped;
}

}  // namespace

DemInfo probe_dem(const TerrainConfig& terrain, const geo::SceneFrame& frame) {
  DatasetPtr dataset = detail::open_raster(terrain.dem);
  return probe(*dataset, terrain, frame);
}

DemGrid read_dem(const TerrainConfig& terrain, const geo::SceneFrame& frame) {
  DatasetPtr dataset = detail::open_raster(terrain.dem);
  const DemInfo info = probe(*dataset, terrain, frame);
  DatasetPtr warped = warp(*dataset, info, terrain, frame);

  DemGrid grid;
  grid.width = info.grid_width;
  grid.height = info.grid_height;
  grid.x_min_m = info.window.x_min_m;
  grid.y_max_m = info.window.y_max_m;
  grid.spacing_m = info.spacing_m;
  grid.heights_m.resize(static_cast<std::size_t>(grid.width) * grid.height);
  GdalErrorCapture errors;
  if (warped->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, grid.width, grid.height,
                                         grid.heights_m.data(), grid.width, grid.height,
                                         GDT_Float32, 0, 0) != CE_None) {
    throw DataError(terrain.dem, "reading the warped grid failed: " + errors.text());
  }
  // Units and scale: value_m = (raw * scale + offset) * metres_per_unit, then datum and offset.
  const double scale = info.scale * info.metres_per_unit;
  const double offset = info.offset * info.metres_per_unit + terrain.height_offset_m;
  std::optional<Egm96Geoid> geoid;
  if (terrain.vertical_datum == VerticalDatum::kEgm96) geoid = Egm96Geoid::load();
  for (int row = 0; row < grid.height; ++row) {
    for (int column = 0; column < grid.width; ++column) {
      float& height = grid.heights_m[grid.index(column, row)];
      if (std::isnan(height)) continue;
      double value = height * scale + offset;
      if (geoid) {
        const GeodeticPosition position =
            frame.to_geodetic({grid.node_x_m(column), grid.node_y_m(row), 0.0});
        value += geoid->undulation_m(position.lat_deg, position.lon_deg);
      }
      height = static_cast<float>(value);
    }
  }
  log::info("DEM {}: {} x {} nodes at {:.3f} m in the scene frame ({} with data)", terrain.dem,
            grid.width, grid.height, grid.spacing_m, grid.count_with_data());
  return grid;
}

}  // namespace littoral::terrain
