#pragma once
// What the manifest records of each layer file (its size and SHA-256) and the check of a
// package's files against it when the package is opened: a file cut short, damaged or taken
// from another package is refused with its path and both figures, before a frame is drawn
// from it. A local package is hashed (once per file, size and modification time in a process);
// a remote one (http(s), /vsis3/, any GDAL virtual path) is checked by size only, since hashing
// would download it whole. `littoral --package-check size|none` (LITTORAL_PACKAGE_CHECK) lowers
// the check for huge packages. Packages prepared before the manifest carried these records are
// opened unchecked.

#include <cstdint>
#include <string>

namespace littoral::package {

struct FileRecord {
  std::uint64_t bytes = 0;
  std::string sha256;  // lower-case hex
};

enum class PackageCheck { kFull, kSize, kNone };

// The check TerrainPackage::open applies from now on (the process's setting; kFull at start).
void set_package_check(PackageCheck check);
PackageCheck package_check();

// Reads the file through GDAL's virtual file system. Throws DataError naming the path.
FileRecord file_record(const std::string& path);
std::string sha256_of(const std::string& path);

// Whether `path` is read through a GDAL network file system (then only its size is checked).
bool remote_path(const std::string& path);

// Throws DataError naming `path` when its size, or under kFull and locally its SHA-256,
// differs from `recorded`.
void check_file(const std::string& path, const FileRecord& recorded, PackageCheck check);

}  // namespace littoral::package
