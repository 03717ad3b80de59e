#include "data-prep/prep.hpp"

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/version.hpp"
#include "data-prep/height_error.hpp"
#include "data-prep/prep_passes.hpp"
#include "package/manifest.hpp"

#include <cpl_vsi.h>
#include <unistd.h>

#include <chrono>
#include <span>
#include <fstream>
#include <cmath>
#include <ctime>

namespace littoral::prep {
namespace {

using namespace detail;
using terrain::detail::DatasetPtr;

constexpr GIntBig kCacheMb = 128;

void check_options(const PrepOptions& options) {
  if (options.dems.empty()) throw InputError("prep needs at least one --dem");
  if (options.lcc.has_value() != options.legend.has_value()) {
    throw InputError(options.lcc ? "--lcc needs --legend (a built-in legend name or a CSV file)"
                                 : "--legend is only used with --lcc");
  }
  const GeodeticPosition& a = options.anchor;
  if (!std::isfinite(a.lat_deg) || std::abs(a.lat_deg) > 90.0 || !std::isfinite(a.lon_deg) ||
      std::abs(a.lon_deg) > 180.0) {
    throw InputError("anchor " + std::to_string(a.lat_deg) + "," + std::to_string(a.lon_deg) +
                     " is not a latitude in [-90, 90] and a longitude in [-180, 180] (degrees)");
  }
  if (options.fill_max_px < 0) throw InputError("--fill-max-px must be 0 or more pixels");
  if (options.coast_blend_px < 1) throw InputError("--coast-blend-px must be 1 or more pixels");
  if (options.shelf_slope && !(*options.shelf_slope > 0.0 && *options.shelf_slope <= 1.0)) {
    throw InputError("--shelf-slope " + std::to_string(*options.shelf_slope) +
                     ": expected a slope in (0, 1] (metres of depth a metre from the coast)");
  }
  if (!(options.shelf_depth_m > 0.0 && options.shelf_depth_m <= 1.0e4)) {
    throw InputError("--shelf-depth " + std::to_string(options.shelf_depth_m) +
                     ": expected a depth in (0, 10000] metres");
  }
  if (options.vertical_datum != "egm96" && options.vertical_datum != "ellipsoid") {
    throw InputError("--vertical-datum '" + options.vertical_datum +
                     "' is not one of egm96, ellipsoid");
  }
  if (std::filesystem::exists(options.out)) {
    throw InputError(options.out.string() +
                     " already exists; prep does not overwrite: remove it or pick another --out");
  }
}

nlohmann::json source_record(const Input& input, const std::string& licence) {
  const auto& s = input.source;
  nlohmann::json record = {
      {"role", input.role}, {"path", s.path}, {"sha256", package::sha256_of(s.path)},
      {"licence", licence}, {"crs", s.crs_name}, {"crs_from_src_srs", input.src_srs_given},
      {"crs_from_cf_axes", s.crs_inferred},
      {"width_px", s.width_px}, {"height_px", s.height_px}, {"data_type", s.data_type},
      {"native_resolution_m", s.native_resolution_m}};
  if (input.role == "dem" || input.role == "bathymetry") {
    record["unit"] = s.unit.empty() ? "m (not stated)" : s.unit;
    record["scale"] = s.scale;
    record["offset"] = s.offset;
    record["metres_per_unit"] = s.metres_per_unit;
  }
  if (s.nodata) record["nodata"] = std::isnan(*s.nodata) ? nlohmann::json("nan")
                                                          : nlohmann::json(*s.nodata);
  return record;
}

nlohmann::json geodetic_extent(const Grid& grid, const geo::SceneFrame& frame) {
  double west = 1e9, east = -1e9, south = 1e9, north = -1e9;
  constexpr int kSamples = 16;
  auto include = [&](double x, double y) {
    const GeodeticPosition p = frame.to_geodetic({x, y, 0.0});
    double lon = p.lon_deg;
    // Keep longitudes continuous with the anchor's across the antimeridian.
    while (lon - frame.anchor().lon_deg > 180.0) lon -= 360.0;
    while (lon - frame.anchor().lon_deg < -180.0) lon += 360.0;
    west = std::min(west, lon);
    east = std::max(east, lon);
    south = std::min(south, p.lat_deg);
    north = std::max(north, p.lat_deg);
  };
  for (int i = 0; i <= kSamples; ++i) {
    const double t = static_cast<double>(i) / kSamples;
    const double x = grid.x_min + t * (grid.x_max() - grid.x_min);
    const double y = grid.y_min() + t * (grid.y_max - grid.y_min());
    include(x, grid.y_min());
    include(x, grid.y_max);
    include(grid.x_min, y);
    include(grid.x_max(), y);
  }
  return {{"west_deg", west}, {"south_deg", south}, {"east_deg", east}, {"north_deg", north}};
}

std::vector<package::LevelSize> level_sizes(const std::filesystem::path& cog, const Grid& grid) {
  DatasetPtr dataset = terrain::detail::open_raster(cog.string());
  GDALRasterBand* band = dataset->GetRasterBand(1);
  std::vector<package::LevelSize> levels = {{grid.width, grid.height, grid.spacing}};
  for (int i = 0; i < band->GetOverviewCount(); ++i) {
    GDALRasterBand* overview = band->GetOverview(i);
    levels.push_back({overview->GetXSize(), overview->GetYSize(),
                      grid.spacing * grid.width / overview->GetXSize()});
  }
  return levels;
}

// Samples of level 0 for the levels' height errors: about a million, every few cells.
constexpr std::int64_t kHeightErrorSamples = 1 << 20;

// Row `row` of a band (or of one of its overviews) as float; throws naming the file.
void read_row(GDALRasterBand& band, const std::filesystem::path& cog, int row, std::span<float> out) {
  if (band.RasterIO(GF_Read, 0, row, band.GetXSize(), 1, out.data(), static_cast<int>(out.size()), 1,
                    GDT_Float32, 0, 0) != CE_None) {
    throw RuntimeFailure(cog.string() + ": reading row " + std::to_string(row) + " back failed");
  }
}

// Each clipmap level's height error (height_error.hpp) from the written COGs.
void add_height_errors(package::PackageManifest& manifest, const std::filesystem::path& elevation_cog,
                       const Grid& grid) {
  DatasetPtr dataset = terrain::detail::open_raster(elevation_cog.string());
  DatasetPtr water = terrain::detail::open_raster(
      (elevation_cog.parent_path() / package::layer_file(package::Layer::kWater)).string());
  GDALRasterBand* band = dataset->GetRasterBand(1);
  GDALRasterBand* mask = water->GetRasterBand(1);
  const auto level_band = [&](int level) { return level == 0 ? band : band->GetOverview(level - 1); };
  PyramidRows pyramid;
  for (int l = 0; l <= band->GetOverviewCount(); ++l) {
    pyramid.sizes.emplace_back(level_band(l)->GetXSize(), level_band(l)->GetYSize());
  }
  pyramid.elevation = [&](int level, int row, std::span<float> out) { read_row(*level_band(level), elevation_cog, row, out); };
  pyramid.water = [&](int row, std::span<std::uint8_t> out) {
    if (mask->RasterIO(GF_Read, 0, row, mask->GetXSize(), 1, out.data(), static_cast<int>(out.size()), 1,
                       GDT_Byte, 0, 0) != CE_None) {
      throw RuntimeFailure(elevation_cog.parent_path().string() + "/water.tif: reading row " +
                           std::to_string(row) + " back failed");
    }
  };
  const int stride = sample_stride(grid.width, grid.height, kHeightErrorSamples);
  const auto start = std::chrono::steady_clock::now();
  HeightErrorSurvey survey = survey_height_errors(
      pyramid, grid.spacing, height_error_levels(grid.width, grid.height), stride);
  manifest.height_errors = std::move(survey.levels);
  manifest.height_error_stride_px = stride;
  manifest.height_error_slope_deg = survey.median_slope_deg;
  manifest.height_error_tile_columns = survey.tile_columns;
  manifest.height_error_tile_rows = survey.tile_rows;
  log::info("prep: the height errors of {} clipmap levels from every {} cells, median slope {:.1f} degrees ({:.0f} ms)",
            manifest.height_errors.size(), stride, manifest.height_error_slope_deg,
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

// Removes the staging directory unless the package was committed.
class Staging {
 public:
  explicit Staging(const std::filesystem::path& out)
      : out_(out),
        path_(out.parent_path() / ("." + out.filename().string() + ".partial-" +
                                   std::to_string(getpid()))) {
    std::filesystem::create_directories(path_ / "work");
  }
  ~Staging() {
    std::error_code ignored;
    if (!committed_) std::filesystem::remove_all(path_, ignored);
  }
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path work(const char* name) const { return path_ / "work" / name; }
  void commit() {
    std::filesystem::remove_all(path_ / "work");
    std::filesystem::rename(path_, out_);
    committed_ = true;
  }

 private:
  std::filesystem::path out_, path_;
  bool committed_ = false;
};

std::string nodata_text(const terrain::detail::RasterSource& source) {
  if (source.nodata) return std::to_string(static_cast<long long>(*source.nodata));
  // No declared no-data: the largest value of the (integer) type stands for "outside the raster".
  const GDALDataType type = GDALGetDataTypeByName(source.data_type.c_str());
  const int bits = std::min(GDALGetDataTypeSizeBits(type), 32);
  const int value_bits = GDALDataTypeIsSigned(type) ? bits - 1 : bits;
  return std::to_string((1LL << value_bits) - 1);
}

void check_unknown_codes(const ClassifyCounts& counts, const Input& lcc, const Legend& legend) {
  if (counts.unknown_px.empty()) return;
  std::string list;
  for (const auto& [code, px] : counts.unknown_px) {
    list += (list.empty() ? "" : ", ") + std::to_string(code) + " (" + std::to_string(px) + " px)";
  }
  throw DataError(lcc.source.path, "has codes that legend '" + legend.name + "' lacks: " + list +
                                       "; give a legend CSV that lists them");
}

// Everything prep did, as the report and the manifest document.
PrepReport make_report(const PrepOptions& options, const Grid& grid, const geo::SceneFrame& frame,
                       const std::string& crs, const std::filesystem::path& elevation_cog,
                       const char* elevation_r, const ClassifyCounts& counts,
                       const FinishCounts& finished, const std::vector<Input>& dems,
                       const std::vector<Input>& others, const Input* lcc,
                       const Input* bathymetry, const Input* user_mask,
                       const std::optional<Legend>& legend) {
  PrepReport report;
  report.width_px = grid.width;
  report.height_px = grid.height;
  report.resolution_m = grid.spacing;
  report.holes_filled = counts.small_holes;
  report.hole_px_filled = counts.small_hole_px;
  report.holes_left = counts.large_holes;
  report.hole_px_left = counts.large_hole_px;
  report.open_sea_px = counts.open_sea_px;
  report.water_px = finished.water_px;
  report.blended_px = finished.blended_px;
  report.shelf_px = finished.shelf_px;

  package::PackageManifest manifest;
  manifest.anchor = options.anchor;
  manifest.vertical_datum = options.vertical_datum;
  manifest.geotransform = grid.geotransform();
  manifest.levels = level_sizes(elevation_cog, grid);
  add_height_errors(manifest, elevation_cog, grid);
  manifest.has_classes = lcc != nullptr;
  if (legend) manifest.legend = legend->name;
  for (const package::Layer layer : package::kLayers) {
    const auto path = elevation_cog.parent_path() / package::layer_file(layer);
    if (std::filesystem::exists(path)) {
      manifest.files[static_cast<std::size_t>(layer)] = package::file_record(path.string());
    }
  }
  nlohmann::json& doc = manifest.document;
  doc["tool"] = {{"name", "littoral prep"}, {"version", kVersion}, {"git", kGitDescribe}};
  doc["created_utc"] = utc_now();
  doc["crs"] = {{"proj", frame.proj_definition()}, {"wkt", crs}};
  doc["grid"] = {{"width_px", grid.width}, {"height_px", grid.height},
                 {"resolution_m", grid.spacing},
                 {"extent_local_m", {{"x_min", grid.x_min}, {"y_min", grid.y_min()},
                                     {"x_max", grid.x_max()}, {"y_max", grid.y_max}}},
                 {"extent_geodetic", geodetic_extent(grid, frame)}};
  doc["layers"]["elevation"] = {{"file", package::layer_file(package::Layer::kElevation)},
                                {"type", "Float32"}, {"unit", "m"}, {"nodata", "nan"},
                                {"min_m", finished.min_m}, {"max_m", finished.max_m},
                                {"resampling", elevation_r}, {"overviews", "average"}};
  doc["layers"]["water"] = {{"file", package::layer_file(package::Layer::kWater)},
                            {"type", "Byte"}, {"values", {{"0", "land"}, {"1", "water"},
                                                          {"255", "no data"}}},
                            {"water_px", finished.water_px}, {"overviews", "mode"}};
  if (lcc) {
    nlohmann::json code_px = nlohmann::json::object();
    for (const auto& [code, px] : counts.code_px) code_px[std::to_string(code)] = px;
    doc["layers"]["classes"] = {{"file", package::layer_file(package::Layer::kClasses)},
                                {"type", "Byte"}, {"nodata", lcc::kNoMaterial},
                                {"code_px", code_px}, {"overviews", "mode"},
                                {"resampling", options.class_resampling == ClassResampling::kMode
                                                   ? "mode" : "nearest"}};
  }
  doc["nodata_policy"] = {
      {"fill_max_px", options.fill_max_px}, {"holes_filled", counts.small_holes},
      {"hole_px_filled", counts.small_hole_px}, {"holes_left", counts.large_holes},
      {"hole_px_left", counts.large_hole_px}, {"open_sea_px", counts.open_sea_px}};
  doc["water_mask"] = {
      {"from", user_mask ? "user mask" : lcc ? "land-cover water classes and open-sea no-data"
                                             : "open-sea no-data (no data reaching the data's edge)"}};
  if (bathymetry) {
    doc["bathymetry"] = {{"coast_blend_px", options.coast_blend_px},
                         {"blended_px", finished.blended_px}};
  }
  if (options.shelf_slope && !bathymetry) {
    doc["shelf"] = {{"rule", "a sea of 0 m: depth = slope x distance to the nearest land cell, to depth_m"},
                    {"slope", *options.shelf_slope}, {"depth_m", options.shelf_depth_m},
                    {"shelf_px", finished.shelf_px}};
  }
  doc["sources"] = nlohmann::json::array();
  for (const Input& input : dems) doc["sources"].push_back(source_record(input, options.licence));
  for (const Input& input : others) doc["sources"].push_back(source_record(input, options.licence));
  report.manifest = package::to_json(manifest);
  return report;
}

}  // namespace

PrepReport run_prep(const PrepOptions& options, Progress& progress) {
  check_options(options);
  // Memory stays bounded whatever the input size: GDAL's block cache is capped (unless the user
  // set GDAL_CACHEMAX) and so is the warper's buffer (kWarpMemoryMb in prep_passes.cpp).
  if (!CPLGetConfigOption("GDAL_CACHEMAX", nullptr)) GDALSetCacheMax64(kCacheMb << 20);
  const geo::SceneFrame frame(options.anchor);
  std::vector<Input> dems;
  for (const auto& path : options.dems) dems.push_back(open_input(path, "dem", options, frame));
  const Grid grid = plan_grid(dems, options);
  std::vector<Input> others;
  auto add_other = [&](const std::optional<std::string>& path, const char* role) -> const Input* {
    if (!path) return nullptr;
    others.push_back(open_input(*path, role, options, frame));
    if (!overlaps(grid, others.back().source.footprint)) {
      throw DataError(*path, std::string("does not overlap the DEM (") + role + " input)");
    }
    return &others.back();
  };
  others.reserve(3);
  const Input* lcc = add_other(options.lcc, "lcc");
  const Input* bathymetry = add_other(options.bathymetry, "bathymetry");
  const Input* user_mask = add_other(options.water_mask, "water_mask");
  std::optional<Legend> legend;
  if (options.legend) legend = load_legend(*options.legend);
  log::info("prep: {} x {} cells at {:.3f} m", grid.width, grid.height, grid.spacing);

  Staging staging(options.out);
  const char* elevation_r = options.elevation_resampling == terrain::Resampling::kCubic ? "cubic" : "bilinear";
  warp_to_grid(dems, grid, frame, {"warping elevation", GDT_Float32, elevation_r, "nan", true},
               staging.work("dem.tif"), progress);
  DatasetPtr dem = open_update(staging.work("dem.tif"));
  const std::string crs = dem->GetProjectionRef();
  DatasetPtr lcc_codes, bathy, mask;
  if (lcc) {
    const char* r = options.class_resampling == ClassResampling::kMode ? "mode" : "near";
    warp_to_grid({lcc, 1}, grid, frame,
                 {"warping land cover", GDALGetDataTypeByName(lcc->source.data_type.c_str()), r,
                  nodata_text(lcc->source), false},
                 staging.work("lcc.tif"), progress);
    lcc_codes = open_update(staging.work("lcc.tif"));
  }
  if (bathymetry) {
    warp_to_grid({bathymetry, 1}, grid, frame,
                 {"warping bathymetry", GDT_Float32, elevation_r, "nan", true},
                 staging.work("bathymetry.tif"), progress);
    bathy = open_update(staging.work("bathymetry.tif"));
  }
  if (user_mask) {
    warp_to_grid({user_mask, 1}, grid, frame, {"warping water mask", GDT_Byte, "near", "255", false},
                 staging.work("mask.tif"), progress);
    mask = open_update(staging.work("mask.tif"));
  }

  NodataComponents components = find_components(*dem, dems, grid, progress);
  DatasetPtr water = create_byte_raster(staging.work("water.tif"), grid, crs, package::kWaterNoData);
  DatasetPtr classes;
  if (lcc) classes = create_byte_raster(staging.work("classes.tif"), grid, crs, lcc::kNoMaterial);
  const ClassifyCounts counts =
      classify(*dem, dems, grid, components,
               {lcc_codes.get(), legend ? &*legend : nullptr, mask.get(), options.fill_max_px},
               *water, classes.get(), progress);
  if (lcc) check_unknown_codes(counts, *lcc, *legend);
  if (counts.small_hole_px > 0) {
    fill_small_holes(*dem, static_cast<int>(std::ceil(std::sqrt(options.fill_max_px))) + 1,
                     progress);
  }
  DatasetPtr proximity;
  if (bathy) {
    water->FlushCache();
    water_proximity(*water, staging.work("proximity.tif"), options.coast_blend_px, progress);
    proximity = open_update(staging.work("proximity.tif"));
  }
  DatasetPtr to_land;
  std::optional<Shelf> shelf;
  if (!bathy && options.shelf_slope) {
    water->FlushCache();
    const double reach_px = options.shelf_depth_m / (*options.shelf_slope * grid.spacing);
    land_proximity(*water, staging.work("to_land.tif"),
                   static_cast<int>(std::min(std::ceil(reach_px) + 1.0, 1.0e6)), progress);
    to_land = open_update(staging.work("to_land.tif"));
    shelf = Shelf{to_land.get(), *options.shelf_slope * grid.spacing, options.shelf_depth_m};
  }
  const FinishCounts finished = finish(*dem, *water, bathy.get(), proximity.get(),
                                       options.coast_blend_px, shelf ? &*shelf : nullptr, progress);

  write_cog(*dem, staging.path() / package::layer_file(package::Layer::kElevation), "AVERAGE",
            "YES", progress, "writing elevation COG");
  write_cog(*water, staging.path() / package::layer_file(package::Layer::kWater), "MODE", "YES",
            progress, "writing water COG");
  if (classes) {
    write_cog(*classes, staging.path() / package::layer_file(package::Layer::kClasses), "MODE",
              "YES", progress, "writing classes COG");
  }

  const PrepReport report = make_report(
      options, grid, frame, crs, staging.path() / package::layer_file(package::Layer::kElevation),
      elevation_r, counts, finished, dems, others, lcc, bathymetry, user_mask, legend);

  const auto manifest_path = staging.path() / package::kManifestFile;
  {
    std::ofstream file(manifest_path);
    file << report.manifest.dump(2) << '\n';
    if (!file) throw RuntimeFailure(manifest_path.string() + ": cannot be written");
  }
  dem.reset();
  water.reset();
  classes.reset();
  lcc_codes.reset();
  bathy.reset();
  mask.reset();
  proximity.reset();
  staging.commit();
  return report;
}

}  // namespace littoral::prep
