#include "terrain/dem_reader.hpp"

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/parallel.hpp"
#include "terrain/detail/gdal_support.hpp"
#include "terrain/detail/raster_source.hpp"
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

void plan_grid(DemInfo& info, const DemSource& terrain) {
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

DemInfo probe(detail::RasterSource& source, const DemSource& terrain) {
  DemInfo info;
  info.path = terrain.dem;
  info.width_px = source.width_px;
  info.height_px = source.height_px;
  info.band_count = source.band_count;
  info.data_type = source.data_type;
  info.nodata = source.nodata;
  info.scale = source.scale;
  info.offset = source.offset;
  info.unit = source.unit;
  info.metres_per_unit = source.metres_per_unit;
  info.crs_name = source.crs_name;
  info.footprint = source.footprint;
  info.native_resolution_m = source.native_resolution_m;
  plan_grid(info, terrain);
  return info;
}

detail::RasterSource open_source(const DemSource& terrain, const geo::SceneFrame& frame) {
  return detail::open_raster_source(terrain.dem, terrain.band, terrain.src_srs, frame,
                                    detail::ValueKind::kHeight);
}

// Warps the chosen band into the grid described by `info`, raw values, NaN for nodata.
DatasetPtr warp(const detail::RasterSource& source_raster, const DemInfo& info,
                const DemSource& terrain, const geo::SceneFrame& frame) {
  GDALDataset& dataset = *source_raster.dataset;
  GdalErrorCapture errors;
  // Select the band (and override the CRS) through a virtual dataset, then warp it.
  std::vector<std::string> translate_args = {"-of", "VRT", "-b", std::to_string(terrain.band)};
  if (terrain.src_srs) {
    translate_args.insert(translate_args.end(), {"-a_srs", *terrain.src_srs});
  } else if (source_raster.crs_inferred) {
    translate_args.insert(translate_args.end(), {"-a_srs", source_raster.crs_definition});
  }
  auto translate_argv = detail::to_argv(translate_args);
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
      "-r", resampling, "-et", "0", "-dstnodata", "nan", "-wo",
      "NUM_THREADS=" + std::to_string(parallel_threads())};  // the warp's output does not depend on it
  auto warp_argv = detail::to_argv(warp_args);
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

std::optional<std::string> prep_src_srs(const std::string& path, const std::optional<std::string>& src_srs) {
  if (!src_srs) return std::nullopt;
  const detail::DatasetPtr probe = detail::open_raster(path);
  const OGRSpatialReference* srs = probe->GetSpatialRef();
  return !srs || srs->IsEmpty() ? src_srs : std::nullopt;
}

DemInfo probe_dem(const DemSource& terrain, const geo::SceneFrame& frame) {
  detail::RasterSource source = open_source(terrain, frame);
  return probe(source, terrain);
}

DemGrid read_dem(const DemSource& terrain, const geo::SceneFrame& frame) {
  detail::RasterSource source = open_source(terrain, frame);
  const DemInfo info = probe(source, terrain);
  DatasetPtr warped = warp(source, info, terrain, frame);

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
  std::shared_ptr<const Egm96Geoid> geoid;
  if (terrain.vertical_datum == VerticalDatum::kEgm96) geoid = Egm96Geoid::shared();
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
