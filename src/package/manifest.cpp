#include "package/manifest.hpp"

#include "core/error.hpp"

namespace littoral::package {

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
      errors.push_back({{"level", i}, {"cell_m", e.cell_m}, {"p95_m", e.p95_m}, {"rms_m", e.rms_m}, {"max_m", e.max_m},
                        {"samples", e.samples}});
    }
    document["height_error"] = {{"stride_px", manifest.height_error_stride_px},
                                {"slope_p50_deg", manifest.height_error_slope_deg}, {"levels", errors}};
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
      for (const auto& e : errors.at("levels")) {
        manifest.height_errors.push_back({e.at("cell_m").get<double>(), e.at("p95_m").get<double>(),
                                          e.at("rms_m").get<double>(), e.at("max_m").get<double>(),
                                          e.at("samples").get<std::int64_t>()});
        const LevelHeightError& added = manifest.height_errors.back();
        if (!(added.p95_m >= 0.0 && added.max_m >= added.p95_m)) {
          throw DataError(source, "has a height_error level whose p95_m is negative or above its max_m");
        }
      }
    }
    manifest.document = document;
    return manifest;
  } catch (const nlohmann::json::exception& e) {
    throw DataError(source, std::string("is not a valid package manifest: ") + e.what());
  }
}

}  // namespace littoral::package
