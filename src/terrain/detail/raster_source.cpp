#include "terrain/detail/raster_source.hpp"

#include "core/error.hpp"
#include "core/log.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string_view>
#include <limits>
#include <memory>

namespace littoral::terrain::detail {
namespace {

using TransformPtr = std::unique_ptr<OGRCoordinateTransformation>;

// Whether a netCDF grid's axes are CF/COARDS longitude and latitude in degrees (GMT's grids,
// ETOPO, GEBCO): a variable with units degrees_east and one with degrees_north (or their CF
// spellings), as GDAL's netCDF driver lists them ("lon#units=degrees_east").
bool has_cf_lon_lat_axes(GDALDataset& dataset) {
  constexpr std::array<std::string_view, 6> kEast{"degrees_east", "degree_east", "degree_e",
                                                  "degrees_e", "degreee", "degreese"};
  constexpr std::array<std::string_view, 6> kNorth{"degrees_north", "degree_north", "degree_n",
                                                   "degrees_n", "degreen", "degreesn"};
  bool east = false, north = false;
  for (char** item = dataset.GetMetadata(); item && *item; ++item) {
    const std::string entry(*item);
    const std::size_t units = entry.find("#units=");
    if (units == std::string::npos) continue;
    std::string value = entry.substr(units + 7);
    std::transform(value.begin(), value.end(), value.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    east = east || std::find(kEast.begin(), kEast.end(), value) != kEast.end();
    north = north || std::find(kNorth.begin(), kNorth.end(), value) != kNorth.end();
  }
  return east && north;
}

OGRSpatialReference source_srs(GDALDataset& dataset, const std::string& path,
                               const std::optional<std::string>& src_srs, bool& inferred) {
  inferred = false;
  if (src_srs) return traditional_srs(*src_srs, path, "src_srs");
  const OGRSpatialReference* srs = dataset.GetSpatialRef();
  if ((!srs || srs->IsEmpty()) && has_cf_lon_lat_axes(dataset)) {
    inferred = true;
    log::info("{}: no CRS, but CF longitude and latitude axes in degrees: read as WGS 84 (EPSG:4326)", path);
    return traditional_srs("EPSG:4326", path, "src_srs");
  }
  if (!srs || srs->IsEmpty()) {
    throw DataError(path,
                    "has no coordinate reference system; give the CRS of its coordinates as "
                    "src_srs (terrain.src_srs in a scene file, --src-srs for prep), for example "
                    "\"EPSG:4326\" for longitude and latitude in degrees");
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

// Map-frame position of source pixel coordinates (column, row; 0,0 = outer corner).
MapPoint pixel_to_map(const std::array<double, 6>& gt, const TransformPtr& to_map, double column,
                      double row, const std::string& path) {
  double x = gt[0] + column * gt[1] + row * gt[2];
  double y = gt[3] + column * gt[4] + row * gt[5];
  if (!to_map->Transform(1, &x, &y)) {
    throw DataError(path, "pixel (" + std::to_string(column) + ", " + std::to_string(row) +
                              ") cannot be transformed into the scene frame");
  }
  return {x, y};
}

// The raster's outer edge, sampled kSamplesPerEdge times per side, in the map frame.
std::vector<MapPoint> raster_outline(const RasterSource& source, const TransformPtr& to_map) {
  constexpr int kSamplesPerEdge = 64;
  const double w = source.width_px, h = source.height_px;
  std::vector<MapPoint> outline;
  outline.reserve(4 * kSamplesPerEdge);
  auto add = [&](double column, double row) {
    outline.push_back(pixel_to_map(source.geotransform, to_map, column, row, source.path));
  };
  for (int i = 0; i < kSamplesPerEdge; ++i) add(w * i / kSamplesPerEdge, 0.0);
  for (int i = 0; i < kSamplesPerEdge; ++i) add(w, h * i / kSamplesPerEdge);
  for (int i = 0; i < kSamplesPerEdge; ++i) add(w - w * i / kSamplesPerEdge, h);
  for (int i = 0; i < kSamplesPerEdge; ++i) add(0.0, h - h * i / kSamplesPerEdge);
  return outline;
}

LocalWindow bounding_box(const std::vector<MapPoint>& outline) {
  LocalWindow box{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (const auto& [x, y] : outline) {
    box.x_min_m = std::min(box.x_min_m, x);
    box.y_min_m = std::min(box.y_min_m, y);
    box.x_max_m = std::max(box.x_max_m, x);
    box.y_max_m = std::max(box.y_max_m, y);
  }
  return box;
}

// Pixel size in the map frame at the source pixel nearest the anchor (the raster centre when the
// anchor lies outside it): the square root of the mapped pixel's area.
double native_resolution(const RasterSource& source, const OGRSpatialReference& src,
                         const OGRSpatialReference& map, const TransformPtr& to_map) {
  const TransformPtr to_source = make_transform(map, src, source.path);
  const std::array<double, 6>& gt = source.geotransform;
  double x = 0.0, y = 0.0;
  double column = 0.5 * source.width_px, row = 0.5 * source.height_px;
  if (to_source->Transform(1, &x, &y)) {
    std::array<double, 6> inverse{};
    if (GDALInvGeoTransform(const_cast<double*>(gt.data()), inverse.data())) {
      const double c = inverse[0] + x * inverse[1] + y * inverse[2];
      const double r = inverse[3] + x * inverse[4] + y * inverse[5];
      if (c >= 0 && r >= 0 && c < source.width_px && r < source.height_px) {
        column = std::floor(c);
        row = std::floor(r);
      }
    }
  }
  const MapPoint origin = pixel_to_map(gt, to_map, column, row, source.path);
  const MapPoint right = pixel_to_map(gt, to_map, column + 1, row, source.path);
  const MapPoint down = pixel_to_map(gt, to_map, column, row + 1, source.path);
  const double area = std::abs((right[0] - origin[0]) * (down[1] - origin[1]) -
                               (right[1] - origin[1]) * (down[0] - origin[0]));
  return std::sqrt(area);
}

void read_band_values(RasterSource& source, ValueKind kind) {
  GDALRasterBand& band = *source.dataset->GetRasterBand(source.band);
  source.data_type = GDALGetDataTypeName(band.GetRasterDataType());
  int has_nodata = 0;
  const double nodata = band.GetNoDataValue(&has_nodata);
  if (has_nodata) source.nodata = nodata;
  source.scale = band.GetScale();
  source.offset = band.GetOffset();
  source.unit = band.GetUnitType();
  if (kind == ValueKind::kClass) return;
  const auto factor = metres_per_unit(source.unit);
  if (!factor) {
    throw DataError(source.path, "band " + std::to_string(source.band) + " has unit '" +
                                     source.unit + "'; expected metres, kilometres or feet");
  }
  source.metres_per_unit = *factor;
}

}  // namespace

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

RasterSource open_raster_source(const std::string& path, int band,
                                const std::optional<std::string>& src_srs,
                                const geo::SceneFrame& frame, ValueKind kind) {
  RasterSource source;
  source.path = path;
  source.dataset = open_raster(path);
  source.band = band;
  source.width_px = source.dataset->GetRasterXSize();
  source.height_px = source.dataset->GetRasterYSize();
  source.band_count = source.dataset->GetRasterCount();
  if (band < 1 || band > source.band_count) {
    throw DataError(path, "has " + std::to_string(source.band_count) + " band(s); band " +
                              std::to_string(band) + " does not exist");
  }
  read_band_values(source, kind);
  if (source.dataset->GetGeoTransform(source.geotransform.data()) != CE_None) {
    throw DataError(path, "has no geotransform (pixel-to-coordinate mapping)");
  }
  const OGRSpatialReference src = source_srs(*source.dataset, path, src_srs, source.crs_inferred);
  const char* name = src.GetName();
  source.crs_name = name ? name : "unnamed";
  char* wkt = nullptr;
  src.exportToWkt(&wkt);
  source.crs_definition = wkt ? wkt : "";
  CPLFree(wkt);
  const OGRSpatialReference map = traditional_srs(frame.proj_definition(), path, "scene frame");
  const TransformPtr to_map = make_transform(src, map, path);
  source.outline = raster_outline(source, to_map);
  source.footprint = bounding_box(source.outline);
  source.native_resolution_m = native_resolution(source, src, map, to_map);
  return source;
}

bool outline_contains(const std::vector<MapPoint>& outline, double x, double y) {
  bool inside = false;
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const auto& [xi, yi] = outline[i];
    const auto& [xj, yj] = outline[j];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

std::vector<char*> to_argv(std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  return argv;
}

}  // namespace littoral::terrain::detail
