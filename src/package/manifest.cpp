#include "package/manifest.hpp"

#include "core/error.hpp"

#include <cmath>
#include <limits>

namespace littoral::package {
namespace {

// Tile values in JSON: a tile without samples (NaN) is null.
nlohmann::json tile_values(const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (const double v : values)
    out.push_back(std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v));
  return out;
}

std::vector<double> tile_values_from(const nlohmann::json& values, std::size_t tiles,
                                     const std::string& source) {
  if (!values.is_array() || values.size() != tiles) {
    throw DataError(source, "has a height_error level whose tile values are not " +
                                std::to_string(tiles) +
                                " numbers (height_error.tiles' columns x rows)");
  }
  std::vector<double> out;
  out.reserve(tiles);
  for (const auto& v : values)
    out.push_back(v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>());
  return out;
}

}  // namespace

const char* layer_name(Layer layer) {
  switch (layer) {
    case Layer::kElevation: return "elevation";
    case Layer::kClasses: return "classes";
    case Layer::kWater: return "water";
  }
  return "?";
}

const char* layer_file(Layer layer) {
  switch (layer) {
    case Layer::kElevation: return "elevation.tif";
    case Layer::kClasses: return "classes.tif";
    case Layer::kWater: return "water.tif";
  }
  return "?";
}

nlohmann::json to_json(const PackageManifest& manifest) {
  nlohmann::json document = manifest.document;
  document["format"] = kFormatName;
  document["format_version"] = kFormatVersion;
  document["anchor"] = {{"lat_deg", manifest.anchor.lat_deg},
                        {"lon_deg", manifest.anchor.lon_deg},
                        {"height_m", manifest.anchor.height_m}};
  document["vertical_datum"] = manifest.vertical_datum;
  document["geotransform"] = manifest.geotransform;
  nlohmann::json levels = nlohmann::json::array();
  for (std::size_t i = 0; i < manifest.levels.size(); ++i) {
    const LevelSize& level = manifest.levels[i];
    levels.push_back({{"level", i},
                      {"width_px", level.width_px},
                      {"height_px", level.height_px},
                      {"resolution_m", level.resolution_m}});
  }
  document["levels"] = levels;
  if (!manifest.height_errors.empty()) {
    nlohmann::json errors = nlohmann::json::array();
    for (std::size_t i = 0; i < manifest.height_errors.size(); ++i) {
      const LevelHeightError& e = manifest.height_errors[i];
      nlohmann::json level = {{"level", i},       {"cell_m", e.cell_m}, {"p95_m", e.p95_m},
                              {"rms_m", e.rms_m}, {"max_m", e.max_m},   {"samples", e.samples}};
      if (!e.tile_p95_m.empty()) {
        level["tile_p95_m"] = tile_values(e.tile_p95_m);
        level["tile_max_m"] = tile_values(e.tile_max_m);
      }
      errors.push_back(std::move(level));
    }
    document["height_error"] = {{"stride_px", manifest.height_error_stride_px},
                                {"slope_p50_deg", manifest.height_error_slope_deg}, {"levels", errors}};
    if (manifest.height_error_tile_columns > 0) {
      document["height_error"]["tiles"] = {{"columns", manifest.height_error_tile_columns},
                                           {"rows", manifest.height_error_tile_rows}};
    }
  }
  document["layers"]["classes"]["present"] = manifest.has_classes;
  if (manifest.has_classes) document["layers"]["classes"]["legend"] = manifest.legend;
  for (const Layer layer : kLayers) {
    const auto& record = manifest.files[static_cast<std::size_t>(layer)];
    if (!record) continue;
    document["layers"][layer_name(layer)]["bytes"] = record->bytes;
    document["layers"][layer_name(layer)]["sha256"] = record->sha256;
  }
  return document;
}

PackageManifest manifest_from_json(const nlohmann::json& document, const std::string& source) {
  try {
    if (document.at("format").get<std::string>() != kFormatName) {
      throw DataError(source, "is not a littoral terrain package manifest");
    }
    const int version = document.at("format_version").get<int>();
    if (version != kFormatVersion) {
      throw DataError(source, "has package format version " + std::to_string(version) +
                                  "; this littoral reads version " +
                                  std::to_string(kFormatVersion));
    }
    PackageManifest manifest;
    const auto& anchor = document.at("anchor");
    manifest.anchor = {anchor.at("lat_deg").get<double>(), anchor.at("lon_deg").get<double>(),
                       anchor.at("height_m").get<double>()};
    manifest.vertical_datum = document.at("vertical_datum").get<std::string>();
    manifest.geotransform = document.at("geotransform").get<std::array<double, 6>>();
    for (const auto& level : document.at("levels")) {
      manifest.levels.push_back({level.at("width_px").get<int>(), level.at("height_px").get<int>(),
                                 level.at("resolution_m").get<double>()});
    }
    if (manifest.levels.empty()) throw DataError(source, "lists no levels");
    const auto& classes = document.at("layers").at("classes");
    manifest.has_classes = classes.at("present").get<bool>();
    if (manifest.has_classes) manifest.legend = classes.at("legend").get<std::string>();
    for (const Layer layer : kLayers) {
      const auto& layers = document.at("layers");
      if (!layers.contains(layer_name(layer))) continue;
      const auto& entry = layers.at(layer_name(layer));
      if (!entry.contains("bytes")) continue;
      manifest.files[static_cast<std::size_t>(layer)] =
          FileRecord{entry.at("bytes").get<std::uint64_t>(), entry.at("sha256").get<std::string>()};
    }
    if (document.contains("height_error")) {
      const auto& errors = document.at("height_error");
      manifest.height_error_stride_px = errors.at("stride_px").get<int>();
      manifest.height_error_slope_deg = errors.at("slope_p50_deg").get<double>();
      if (errors.contains("tiles")) {
        manifest.height_error_tile_columns = errors.at("tiles").at("columns").get<int>();
        manifest.height_error_tile_rows = errors.at("tiles").at("rows").get<int>();
        if (manifest.height_error_tile_columns < 1 || manifest.height_error_tile_rows < 1 ||
            manifest.height_error_tile_columns > kMaxHeightErrorTiles ||
            manifest.height_error_tile_rows > kMaxHeightErrorTiles) {
          throw DataError(source, "has height_error.tiles outside 1 .. " +
                                      std::to_string(kMaxHeightErrorTiles) + " columns and rows");
        }
      }
      const auto tiles = static_cast<std::size_t>(manifest.height_error_tile_columns) *
                         static_cast<std::size_t>(manifest.height_error_tile_rows);
      for (const auto& e : errors.at("levels")) {
        LevelHeightError added;
        added.cell_m = e.at("cell_m").get<double>();
        added.p95_m = e.at("p95_m").get<double>();
        added.rms_m = e.at("rms_m").get<double>();
        added.max_m = e.at("max_m").get<double>();
        added.samples = e.at("samples").get<std::int64_t>();
        if (!(added.p95_m >= 0.0 && added.max_m >= added.p95_m)) {
          throw DataError(source, "has a height_error level whose p95_m is negative or above its max_m");
        }
        if (tiles > 0) {
          added.tile_p95_m = tile_values_from(e.at("tile_p95_m"), tiles, source);
          added.tile_max_m = tile_values_from(e.at("tile_max_m"), tiles, source);
          for (std::size_t t = 0; t < tiles; ++t) {
            const double p95 = added.tile_p95_m[t], max = added.tile_max_m[t];
            if (std::isnan(p95) != std::isnan(max) ||
                (!std::isnan(p95) && !(p95 >= 0.0 && max >= p95))) {
              throw DataError(source,
                              "has a height_error tile whose tile_p95_m is negative, above its "
                              "tile_max_m, or given without it");
            }
          }
        }
        manifest.height_errors.push_back(std::move(added));
      }
    }
    manifest.document = document;
    return manifest;
  } catch (const nlohmann::json::exception& e) {
    throw DataError(source, std::string("is not a valid package manifest: ") + e.what());
  }
}

}  // namespace littoral::package
