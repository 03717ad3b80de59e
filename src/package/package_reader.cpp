#include "package/package_reader.hpp"

#include "core/check.hpp"
#include "core/error.hpp"

#include <cpl_conv.h>
#include <cpl_vsi.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

namespace littoral::package {
namespace {

using terrain::detail::GdalErrorCapture;

std::string gdal_location(std::string location) {
  while (location.size() > 1 && location.back() == '/') location.pop_back();
  if (location.rfind("http://", 0) == 0 || location.rfind("https://", 0) == 0) {
    return "/vsicurl/" + location;
  }
  return location;
}

std::string read_text(const std::string& path) {
  GdalErrorCapture errors;
  VSILFILE* file = VSIFOpenL(path.c_str(), "rb");
  if (!file) {
    throw DataError(path, "cannot be opened" +
                              (errors.text().empty() ? std::string() : ": " + errors.text()));
  }
  std::string text;
  char buffer[8192];
  std::size_t count = 0;
  while ((count = VSIFReadL(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, count);
  VSIFCloseL(file);
  return text;
}

// GDAL's network settings for a remote package, where the user (environment or --config) has
// not chosen them: a read answered 429 or 5xx, or timed out, is retried 3 times (GDAL doubles
// the delay from 0.5 s); connecting may take 10 s and one request 60 s (a 16 KiB chunk at
// 100 kB/s takes 0.2 s); no directory listing is asked for, since a package names its files.
void apply_http_defaults() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const auto& [key, value] : {std::pair{"GDAL_HTTP_MAX_RETRY", "3"},
                                     std::pair{"GDAL_HTTP_RETRY_DELAY", "0.5"},
                                     std::pair{"GDAL_HTTP_CONNECTTIMEOUT", "10"},
                                     std::pair{"GDAL_HTTP_TIMEOUT", "60"},
                                     std::pair{"GDAL_DISABLE_READDIR_ON_OPEN", "EMPTY_DIR"}}) {
      if (!CPLGetConfigOption(key, nullptr)) CPLSetConfigOption(key, value);
    }
  });
}

}  // namespace

TerrainPackage TerrainPackage::open(const std::string& location) {
  terrain::detail::ensure_gdal_registered();
  TerrainPackage package;
  package.location_ = gdal_location(location);
  if (remote_path(package.location_)) apply_http_defaults();
  const std::string manifest_path = package.location_ + "/" + kManifestFile;
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(read_text(manifest_path));
  } catch (const nlohmann::json::parse_error& e) {
    throw DataError(manifest_path, std::string("is not valid JSON: ") + e.what());
  }
  package.manifest_ = manifest_from_json(document, manifest_path);
  const PackageCheck check = package_check();
  for (const Layer layer : kLayers) {
    const auto& record = package.manifest_.files[static_cast<std::size_t>(layer)];
    if (record && (layer != Layer::kClasses || package.manifest_.has_classes)) {
      check_file(package.layer_path(layer), *record, check);
    }
  }
  return package;
}

std::string TerrainPackage::layer_path(Layer layer) const {
  return location_ + "/" + layer_file(layer);
}

WindowReader::WindowReader(const TerrainPackage& package) : package_(&package) {}

void WindowReader::reopen() {
  for (auto& dataset : datasets_) dataset.reset();
  if (remote_path(package_->location())) VSICurlPartialClearCache(package_->location().c_str());
}

GDALRasterBand& WindowReader::band(Layer layer, int level) {
  const auto index = static_cast<std::size_t>(layer);
  if (layer == Layer::kClasses && !package_->manifest().has_classes) {
    throw DataError(package_->location(), "has no land-cover class layer (prep ran without --lcc)");
  }
  if (!datasets_[index]) datasets_[index] = terrain::detail::open_raster(package_->layer_path(layer));
  GDALRasterBand* full = datasets_[index]->GetRasterBand(1);
  if (level < 0 || level >= package_->level_count()) {
    throw DataError(package_->location(), "has levels 0.." +
                                              std::to_string(package_->level_count() - 1) +
                                              "; level " + std::to_string(level) + " requested");
  }
  if (level == 0) return *full;
  GDALRasterBand* overview = full->GetOverview(level - 1);
  if (!overview) {
    throw DataError(package_->layer_path(layer),
                    "lacks overview " + std::to_string(level - 1) + " for level " +
                        std::to_string(level));
  }
  return *overview;
}

void WindowReader::read(Layer layer, int level, const Window& window, void* out,
                        std::size_t out_size, GDALDataType type) {
  LITTORAL_CHECK(window.width >= 0 && window.height >= 0, "window size is not negative");
  LITTORAL_CHECK(out_size >= static_cast<std::size_t>(window.width) * window.height,
                 "the buffer holds the window");
  GDALRasterBand& source = band(layer, level);
  const int x0 = std::max(window.x, 0), y0 = std::max(window.y, 0);
  const int x1 = std::min(window.x + window.width, source.GetXSize());
  const int y1 = std::min(window.y + window.height, source.GetYSize());
  if (x1 <= x0 || y1 <= y0) return;
  const int pixel = GDALGetDataTypeSizeBytes(type);
  auto* first = static_cast<std::byte*>(out) +
                (static_cast<std::size_t>(y0 - window.y) * window.width + (x0 - window.x)) * pixel;
  GdalErrorCapture errors;
  if (source.RasterIO(GF_Read, x0, y0, x1 - x0, y1 - y0, first, x1 - x0, y1 - y0, type, pixel,
                      static_cast<GSpacing>(window.width) * pixel) != CE_None) {
    // Remote: the server, the network or the bytes served failed, not necessarily the package.
    const std::string what = "reading package level " + std::to_string(level) + " failed: " + errors.text();
    if (remote_path(package_->location())) throw RuntimeFailure(package_->layer_path(layer) + ": " + what);
    throw DataError(package_->layer_path(layer), what);
  }
  bytes_read_ += static_cast<std::uint64_t>(x1 - x0) * (y1 - y0) * pixel;
}

void WindowReader::read_elevation(int level, const Window& window, std::span<float> out) {
  std::fill(out.begin(), out.end(), std::numeric_limits<float>::quiet_NaN());
  read(Layer::kElevation, level, window, out.data(), out.size(), GDT_Float32);
}

void WindowReader::read_classes(int level, const Window& window, std::span<std::uint8_t> out) {
  std::fill(out.begin(), out.end(), std::uint8_t{255});
  read(Layer::kClasses, level, window, out.data(), out.size(), GDT_Byte);
}

void WindowReader::read_water(int level, const Window& window, std::span<std::uint8_t> out) {
  std::fill(out.begin(), out.end(), kWaterNoData);
  read(Layer::kWater, level, window, out.data(), out.size(), GDT_Byte);
}

}  // namespace littoral::package
