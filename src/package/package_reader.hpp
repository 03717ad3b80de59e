#pragma once
// Runtime side of the terrain package (manifest.hpp): opens a package from a directory, an
// http(s) URL (read through GDAL's /vsicurl/) or any GDAL virtual path (/vsis3/..., /vsigs/...)
// and reads windows of a layer at a level into caller buffers. A TerrainPackage is immutable and
// shared; each I/O thread makes its own WindowReader, which holds its own GDAL dataset handles
// (GDAL handles must not be shared between threads). A remote package gets GDAL's retry and
// timeout settings the user has not set (package_reader.cpp, docs/reliability.md).

#include "package/manifest.hpp"
#include "terrain/detail/gdal_support.hpp"

#include <cstdint>
#include <span>
#include <string>

namespace littoral::package {

class TerrainPackage {
 public:
  // Throws DataError naming the location when the manifest is missing or unreadable, and naming
  // the file when a layer file differs from the manifest's record of it (package_check()).
  static TerrainPackage open(const std::string& location);

  const PackageManifest& manifest() const { return manifest_; }
  const std::string& location() const { return location_; }   // GDAL path prefix
  std::string layer_path(Layer layer) const;
  int level_count() const { return static_cast<int>(manifest_.levels.size()); }

 private:
  std::string location_;
  PackageManifest manifest_;
};

// A window of one level: columns [x, x + width), rows [y, y + height) of that level's grid.
// Parts outside the level are filled with the layer's no-data value (NaN or 255).
struct Window {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

// A read that fails throws DataError naming the file and the package level, or RuntimeFailure
// with the same message for a remote package (the server or the network may be at fault).
class WindowReader {
 public:
  explicit WindowReader(const TerrainPackage& package);

  void read_elevation(int level, const Window& window, std::span<float> out);
  void read_classes(int level, const Window& window, std::span<std::uint8_t> out);
  void read_water(int level, const Window& window, std::span<std::uint8_t> out);

  std::uint64_t bytes_read() const { return bytes_read_; }
  // Closes the datasets (and, for a remote package, drops GDAL's cached state of its files), so
  // that the next read opens them afresh: after a read failed, since a server that went away
  // may have come back.
  void reopen();

 private:
  GDALRasterBand& band(Layer layer, int level);
  void read(Layer layer, int level, const Window& window, void* out, std::size_t out_size,
            GDALDataType type);

  const TerrainPackage* package_;
  std::array<terrain::detail::DatasetPtr, 3> datasets_;
  std::uint64_t bytes_read_ = 0;
};

}  // namespace littoral::package
