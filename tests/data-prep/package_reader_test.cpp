// The package reader: windows at every level from disk, and the same bytes over HTTP from a real
// nginx on loopback (started by the test) through GDAL's /vsicurl/; layer files checked against
// the manifest's sizes and SHA-256 on open.

#include "package/package_reader.hpp"
#include "core/error.hpp"
#include "data-prep/height_error.hpp"
#include "data-prep/prep_fixtures.hpp"
#include "package/file_check.hpp"
#include "support/nginx.hpp"

#include <cpl_vsi.h>
#include <gdal_priv.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

namespace littoral::prep::test {
namespace {

using ::testing::HasSubstr;

class PackageReaderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    options_ = new PrepOptions(options_for("reader", {lanjaron_dem()}, lanjaron_anchor()));
    options_->resolution_m = 50.0;
    run_quietly(*options_);
  }
  static void TearDownTestSuite() { delete options_; }
  static PrepOptions* options_;
};
PrepOptions* PackageReaderTest::options_ = nullptr;

TEST_F(PackageReaderTest, WindowsAtEveryLevelEqualTheCogBands) {
  const auto package = package::TerrainPackage::open(options_->out.string());
  ASSERT_GE(package.level_count(), 2);
  package::WindowReader reader(package);
  const std::string path = package.layer_path(package::Layer::kElevation);
  for (int level = 0; level < package.level_count(); ++level) {
    const auto expected = read_float(path, level - 1);
    ASSERT_EQ(expected.width, package.manifest().levels[static_cast<std::size_t>(level)].width_px);
    std::vector<float> window(static_cast<std::size_t>(expected.width) * expected.height);
    reader.read_elevation(level, {0, 0, expected.width, expected.height}, window);
    for (std::size_t k = 0; k < window.size(); ++k) {
      ASSERT_TRUE(window[k] == expected.values[k] ||
                  (std::isnan(window[k]) && std::isnan(expected.values[k])))
          << "level " << level << " pixel " << k;
    }
  }
}

TEST_F(PackageReaderTest, ThreadsWithTheirOwnReadersReadTheSame) {
  const auto package = package::TerrainPackage::open(options_->out.string());
  const auto& size = package.manifest().levels[0];
  auto read_all = [&](std::vector<float>& out) {
    package::WindowReader reader(package);
    out.resize(static_cast<std::size_t>(size.width_px) * size.height_px);
    for (int row = 0; row < size.height_px; row += 32) {
      const int rows = std::min(32, size.height_px - row);
      reader.read_elevation(0, {0, row, size.width_px, rows},
                            std::span<float>(out).subspan(static_cast<std::size_t>(row) * size.width_px,
                                                          static_cast<std::size_t>(rows) * size.width_px));
    }
  };
  std::vector<float> a, b, c;
  read_all(a);
  std::thread first([&] { read_all(b); }), second([&] { read_all(c); });
  first.join();
  second.join();
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(a.data(), c.data(), a.size() * sizeof(float)));
}

TEST_F(PackageReaderTest, WindowsReachingOutsideAreNoData) {
  const auto package = package::TerrainPackage::open(options_->out.string());
  package::WindowReader reader(package);
  const auto full = read_float(package.layer_path(package::Layer::kElevation));
  // A window hanging over the left edge of the middle rows: the outside columns are NaN, the
  // inside ones are the file's values (some of which hold data).
  const int row0 = full.height / 2;
  std::vector<float> window(16 * 16);
  reader.read_elevation(0, {-8, row0, 16, 16}, window);
  int with_data = 0;
  for (int r = 0; r < 16; ++r) {
    for (int c = 0; c < 16; ++c) {
      const float value = window[static_cast<std::size_t>(r) * 16 + c];
      if (c < 8) {
        EXPECT_TRUE(std::isnan(value));
        continue;
      }
      const float expected = full.at(c - 8, row0 + r);
      EXPECT_TRUE(value == expected || (std::isnan(value) && std::isnan(expected)));
      with_data += !std::isnan(value);
    }
  }
  EXPECT_GT(with_data, 0);
  std::vector<std::uint8_t> water(16 * 16);
  reader.read_water(0, {full.width + 100, 0, 16, 16}, water);
  for (auto value : water) EXPECT_EQ(value, package::kWaterNoData);
}

TEST_F(PackageReaderTest, BadRequestsAreNamed) {
  const auto package = package::TerrainPackage::open(options_->out.string());
  package::WindowReader reader(package);
  std::vector<std::uint8_t> classes(4);
  EXPECT_THROW(reader.read_classes(0, {0, 0, 2, 2}, classes), DataError);
  std::vector<float> heights(4);
  try {
    reader.read_elevation(package.level_count(), {0, 0, 2, 2}, heights);
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("requested"));
  }
  EXPECT_THROW(package::TerrainPackage::open(options_->out.parent_path().string()), DataError);
}

// A copy of the package, for damaging.
std::filesystem::path copy_of(const std::filesystem::path& package, const std::string& name) {
  const auto dir = littoral::test::fresh_output_dir("prep/" + name);
  std::filesystem::copy(package, dir / "package", std::filesystem::copy_options::recursive);
  return dir / "package";
}

void flip_byte(const std::filesystem::path& file, std::uintmax_t at) {
  std::fstream stream(file, std::ios::in | std::ios::out | std::ios::binary);
  stream.seekg(static_cast<std::streamoff>(at));
  const char byte = static_cast<char>(stream.get() ^ 0x5a);
  stream.seekp(static_cast<std::streamoff>(at));
  stream.put(byte);
}

std::string open_error(const std::filesystem::path& package) {
  try {
    package::TerrainPackage::open(package.string());
  } catch (const DataError& e) {
    return e.what();
  }
  return "opened";
}

TEST_F(PackageReaderTest, TheManifestRecordsEachLayerFilesSizeAndSha256) {
  const auto package = package::TerrainPackage::open(options_->out.string());
  for (const package::Layer layer : {package::Layer::kElevation, package::Layer::kWater}) {
    const auto& record = package.manifest().files[static_cast<std::size_t>(layer)];
    ASSERT_TRUE(record) << package::layer_name(layer);
    const auto path = options_->out / package::layer_file(layer);
    EXPECT_EQ(record->bytes, std::filesystem::file_size(path));
    EXPECT_EQ(record->sha256, package::sha256_of(path.string()));
    EXPECT_EQ(record->sha256.size(), 64u);
    const auto& entry = package.manifest().document["layers"][package::layer_name(layer)];
    EXPECT_EQ(entry["bytes"], record->bytes);
  }
  EXPECT_FALSE(package.manifest().files[static_cast<std::size_t>(package::Layer::kClasses)]);
  // The SHA-256 of the empty input (FIPS 180-2 test vectors).
  const auto empty = littoral::test::fresh_output_dir("prep/sha") / "empty";
  std::ofstream(empty).close();
  EXPECT_EQ(package::sha256_of(empty.string()),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST_F(PackageReaderTest, TheManifestRecordsEachLevelsHeightErrorsPerTile) {
  const auto package = package::TerrainPackage::open(options_->out.string());
  const package::PackageManifest& manifest = package.manifest();
  ASSERT_EQ(manifest.height_error_tile_columns, kHeightErrorTiles);
  ASSERT_EQ(manifest.height_error_tile_rows, kHeightErrorTiles);
  ASSERT_GE(manifest.height_errors.size(), 3u);
  for (const package::LevelHeightError& e : manifest.height_errors) {
    ASSERT_EQ(e.tile_p95_m.size(), 64u);
    // The level's largest is its largest tile's; a tile's p95 is within its largest.
    double largest = 0.0;
    for (std::size_t t = 0; t < 64; ++t) {
      if (std::isnan(e.tile_max_m[t])) continue;
      largest = std::max(largest, e.tile_max_m[t]);
      EXPECT_LE(e.tile_p95_m[t], e.tile_max_m[t]);
    }
    EXPECT_DOUBLE_EQ(largest, e.max_m);
  }
  // Written and read back the same; a tile list of the wrong length is refused by name.
  const package::PackageManifest again =
      package::manifest_from_json(package::to_json(manifest), "again.json");
  EXPECT_EQ(again.height_errors[2].tile_max_m, manifest.height_errors[2].tile_max_m);
  nlohmann::json bad = package::to_json(manifest);
  bad["height_error"]["levels"][1]["tile_p95_m"].erase(0);
  try {
    package::manifest_from_json(bad, "bad.json");
    ADD_FAILURE() << "a short tile list read";
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.json"));
    EXPECT_THAT(e.what(), HasSubstr("not 64 numbers"));
  }
}

TEST_F(PackageReaderTest, ADamagedOrShortenedLayerFileIsRefusedWithItsPath) {
  const auto damaged = copy_of(options_->out, "damaged");
  const auto elevation = damaged / "elevation.tif";
  flip_byte(elevation, std::filesystem::file_size(elevation) / 2);
  std::string error = open_error(damaged);
  EXPECT_THAT(error, HasSubstr(elevation.string()));
  EXPECT_THAT(error, HasSubstr("has SHA-256"));
  EXPECT_THAT(error, HasSubstr("manifest records"));

  const auto shortened = copy_of(options_->out, "shortened");
  const auto water = shortened / "water.tif";
  const auto bytes = std::filesystem::file_size(water);
  std::filesystem::resize_file(water, bytes - 100);
  error = open_error(shortened);
  EXPECT_THAT(error, HasSubstr(water.string()));
  EXPECT_THAT(error, HasSubstr("has " + std::to_string(bytes - 100) + " bytes; the package's manifest records " +
                               std::to_string(bytes)));

  // Checked by size only, the damaged copy opens and the shortened does not; unchecked, both.
  package::set_package_check(package::PackageCheck::kSize);
  EXPECT_EQ(open_error(damaged), "opened");
  EXPECT_THAT(open_error(shortened), HasSubstr("bytes"));
  package::set_package_check(package::PackageCheck::kNone);
  EXPECT_EQ(open_error(shortened), "opened");
  package::set_package_check(package::PackageCheck::kFull);
  EXPECT_THAT(open_error(damaged), HasSubstr("has SHA-256"));
}

using littoral::test::Nginx;

TEST_F(PackageReaderTest, ServedOverHttpItReadsTheSameBytesAsFromDisk) {
  setenv("no_proxy", "127.0.0.1", 1);
  CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", "EMPTY_DIR");
  Nginx server(options_->out.parent_path());
  const auto local = package::TerrainPackage::open(options_->out.string());
  const auto remote = package::TerrainPackage::open(server.url() + "/" +
                                                    options_->out.filename().string());
  EXPECT_EQ(remote.manifest().document, local.manifest().document);
  package::WindowReader from_disk(local), over_http(remote);
  for (int level = 0; level < local.level_count(); ++level) {
    const auto& size = local.manifest().levels[static_cast<std::size_t>(level)];
    const package::Window window{size.width_px / 4, size.height_px / 4, size.width_px / 2,
                                 size.height_px / 2};
    std::vector<float> a(static_cast<std::size_t>(window.width) * window.height), b(a.size());
    from_disk.read_elevation(level, window, a);
    over_http.read_elevation(level, window, b);
    ASSERT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(float))) << "level " << level;
    std::vector<std::uint8_t> wa(a.size()), wb(a.size());
    from_disk.read_water(level, window, wa);
    over_http.read_water(level, window, wb);
    ASSERT_EQ(wa, wb) << "level " << level;
  }
  EXPECT_GT(over_http.bytes_read(), 0u);
  CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", nullptr);
}

// The byte offset and size of tile (0, 0) of the full-resolution elevation (GDAL's TIFF domain).
std::pair<std::uintmax_t, std::uintmax_t> first_tile(const std::filesystem::path& cog) {
  GDALDataset* dataset = GDALDataset::Open(cog.string().c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY);
  EXPECT_NE(dataset, nullptr);
  GDALRasterBand* band = dataset->GetRasterBand(1);
  const std::uintmax_t offset = std::stoull(band->GetMetadataItem("BLOCK_OFFSET_0_0", "TIFF"));
  const std::uintmax_t size = std::stoull(band->GetMetadataItem("BLOCK_SIZE_0_0", "TIFF"));
  GDALClose(dataset);
  return {offset, size};
}

// One tile's compressed bytes damaged (the file's size unchanged): locally the SHA-256 refuses
// the package; checked by size, or served over HTTP, it opens and reading that tile fails,
// naming the file (or URL) and the level; the tiles around it still read.
TEST_F(PackageReaderTest, ADamagedTileFailsItsReadsWithTheFileAndLevel) {
  const auto damaged = copy_of(options_->out, "tile");
  const auto elevation = damaged / "elevation.tif";
  const auto [offset, size] = first_tile(elevation);
  ASSERT_GT(size, 64u);
  for (std::uintmax_t at = offset + 16; at < offset + size; at += size / 8) flip_byte(elevation, at);
  EXPECT_THAT(open_error(damaged), HasSubstr("has SHA-256"));
  // GDAL's block (0, 0) is the first 256 x 256 cells of the first rows (the north-west).
  const auto read_both = [](const package::TerrainPackage& package) {
    package::WindowReader reader(package);
    std::vector<float> cells(16 * 16);
    const auto& full = package.manifest().levels[0];
    reader.read_elevation(0, {full.width_px - 16, full.height_px - 16, 16, 16}, cells);  // another tile
    EXPECT_FALSE(std::isnan(cells[0]));
    reader.read_elevation(0, {8, 8, 16, 16}, cells);
  };
  package::set_package_check(package::PackageCheck::kSize);
  try {
    read_both(package::TerrainPackage::open(damaged.string()));
    FAIL() << "the damaged tile read";
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr(elevation.string() + ": reading package level 0 failed"));
  }
  package::set_package_check(package::PackageCheck::kFull);
  setenv("no_proxy", "127.0.0.1", 1);
  Nginx server(damaged.parent_path());
  try {
    read_both(package::TerrainPackage::open(server.url() + "/package"));   // checked by size
    FAIL() << "the damaged tile read";
  } catch (const RuntimeFailure& e) {
    EXPECT_THAT(e.what(), HasSubstr("/vsicurl/" + server.url() + "/package/elevation.tif: reading package level 0 failed"));
  }
}

TEST_F(PackageReaderTest, OverHttpALayerFileIsCheckedBySize) {
  setenv("no_proxy", "127.0.0.1", 1);
  CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", "EMPTY_DIR");
  const auto damaged = copy_of(options_->out, "served");
  const auto elevation = damaged / "elevation.tif";
  flip_byte(elevation, std::filesystem::file_size(elevation) / 2);
  Nginx server(damaged.parent_path());
  EXPECT_NO_THROW(package::TerrainPackage::open(server.url() + "/package"));  // same size
  std::filesystem::resize_file(damaged / "water.tif", std::filesystem::file_size(damaged / "water.tif") - 1);
  VSICurlClearCache();
  try {
    package::TerrainPackage::open(server.url() + "/package");
    FAIL() << "opened";
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/vsicurl/" + server.url() + "/package/water.tif"));
    EXPECT_THAT(e.what(), HasSubstr("manifest records"));
  }
  std::filesystem::remove(damaged / "water.tif");
  VSICurlClearCache();
  try {
    package::TerrainPackage::open(server.url() + "/package");
    FAIL() << "opened";
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("water.tif: cannot be reached"));
  }
  CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", nullptr);
}

}  // namespace
}  // namespace littoral::prep::test
