#include "package/file_check.hpp"

#include "core/error.hpp"
#include "terrain/detail/gdal_support.hpp"

#include <cpl_vsi.h>
#include <openssl/evp.h>

#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

namespace littoral::package {
namespace {

std::atomic<PackageCheck> g_check{PackageCheck::kFull};

// Files hashed and found right in this process: (path, size, mtime) — a render opens its
// package more than once (the plan, then the world).
std::mutex g_verified_mutex;
std::set<std::string> g_verified;

std::string advice() {
  return " (the file is damaged, cut short or from another package: copy or prepare the package "
         "again; `littoral --package-check none` opens it unchecked)";
}

}  // namespace

void set_package_check(PackageCheck check) { g_check = check; }
PackageCheck package_check() { return g_check; }

bool remote_path(const std::string& path) {
  return path.rfind("/vsi", 0) == 0 && path.rfind("/vsimem/", 0) != 0;
}

std::string sha256_of(const std::string& path) {
  VSILFILE* file = VSIFOpenL(path.c_str(), "rb");
  if (!file) throw DataError(path, "cannot be read for its checksum");
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context(EVP_MD_CTX_new(),
                                                                         &EVP_MD_CTX_free);
  EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr);
  std::vector<unsigned char> buffer(1 << 20);
  std::size_t count = 0;
  while ((count = VSIFReadL(buffer.data(), 1, buffer.size(), file)) > 0) {
    EVP_DigestUpdate(context.get(), buffer.data(), count);
  }
  VSIFCloseL(file);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_DigestFinal_ex(context.get(), digest, &length);
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) {
    char byte[3];
    std::snprintf(byte, sizeof byte, "%02x", digest[i]);
    hex += byte;
  }
  return hex;
}

FileRecord file_record(const std::string& path) {
  VSIStatBufL stat{};
  if (VSIStatL(path.c_str(), &stat) != 0) throw DataError(path, "cannot be read for its size");
  return {static_cast<std::uint64_t>(stat.st_size), sha256_of(path)};
}

void check_file(const std::string& path, const FileRecord& recorded, PackageCheck check) {
  if (check == PackageCheck::kNone) return;
  terrain::detail::GdalErrorCapture errors;
  VSIStatBufL stat{};
  if (VSIStatL(path.c_str(), &stat) != 0) {
    throw DataError(path, "cannot be reached" +
                              (errors.text().empty() ? std::string() : ": " + errors.text()));
  }
  const auto bytes = static_cast<std::uint64_t>(stat.st_size);
  if (bytes != recorded.bytes) {
    throw DataError(path, "has " + std::to_string(bytes) + " bytes; the package's manifest records " +
                              std::to_string(recorded.bytes) + advice());
  }
  if (check != PackageCheck::kFull || remote_path(path) || recorded.sha256.empty()) return;
  const std::string key = path + '|' + std::to_string(bytes) + '|' + std::to_string(stat.st_mtime);
  {
    const std::lock_guard lock(g_verified_mutex);
    if (g_verified.count(key)) return;
  }
  const std::string sha256 = sha256_of(path);
  if (sha256 != recorded.sha256) {
    throw DataError(path, "has SHA-256 " + sha256 + "; the package's manifest records " +
                              recorded.sha256 + advice());
  }
  const std::lock_guard lock(g_verified_mutex);
  g_verified.insert(key);
}

}  // namespace littoral::package
