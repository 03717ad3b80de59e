#include "points/height_raster.hpp"

#include "core/error.hpp"
#include "core/order_statistics.hpp"
#include "points/point_crs.hpp"

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

namespace littoral::points {

double off_nadir_deg(const geo::SceneFrame& frame, const geo::SensorPose& pose) {
  const glm::dvec3 up = frame.level_frame_in_enu(pose.geodetic)[2];
  const double cosine = std::clamp(-glm::dot(pose.forward(), up), -1.0, 1.0);
  return std::acos(cosine) * 180.0 / std::numbers::pi;
}

HeightRaster height_raster(std::span<const float> range_m, const geo::PinholeIntrinsics& intrinsics,
                           const geo::SensorPose& pose, const geo::SceneFrame& frame) {
  HeightRaster raster;
  const PointTransform utm({CrsKind::kUtm, 0}, frame);
  raster.epsg = std::stoi(utm.name().substr(5));
  std::vector<glm::dvec3> points;
  std::vector<float> ranges;
  const geo::PixelRays pixel_ray(intrinsics, pose);
  for (int row = 0; row < intrinsics.height_px; ++row) {
    for (int column = 0; column < intrinsics.width_px; ++column) {
      const float range = range_m[static_cast<std::size_t>(row) * intrinsics.width_px + column];
      if (std::isnan(range)) continue;
      const glm::dvec3 ray = pixel_ray({column + 0.5, row + 0.5});
      points.push_back(pose.position_enu + static_cast<double>(range) * ray);
      ranges.push_back(range);
    }
  }
  if (points.empty()) return raster;
  utm.transform(points);
  std::vector<float> sorted(ranges);
  const double median_range = upper_median(std::span(sorted));
  double cell =
      std::max(1e-3, std::round(1000.0 * median_range / intrinsics.focal_length_px()) / 1000.0);
  glm::dvec3 low = points.front(), high = points.front();
  for (const glm::dvec3& p : points) {
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  const double pixels = static_cast<double>(intrinsics.width_px) * intrinsics.height_px;
  const auto cells = [&](double c) {
    return (std::floor(high.x / c) - std::floor(low.x / c) + 1.0) * (std::floor(high.y / c) - std::floor(low.y / c) + 1.0);
  };
  while (cells(cell) > 4.0 * pixels) cell *= 2.0;
  raster.cell_m = cell;
  raster.west_m = std::floor(low.x / cell) * cell;
  raster.north_m = (std::floor(high.y / cell) + 1.0) * cell;
  raster.width = static_cast<int>(std::floor(high.x / cell) - std::floor(low.x / cell)) + 1;
  raster.height = static_cast<int>(std::floor(high.y / cell) - std::floor(low.y / cell)) + 1;
  const std::size_t size = static_cast<std::size_t>(raster.width) * raster.height;
  std::vector<double> height_sum(size, 0.0), range_sum(size, 0.0);
  std::vector<int> count(size, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int x = std::clamp(static_cast<int>(std::floor((points[i].x - raster.west_m) / cell)), 0, raster.width - 1);
    const int y = std::clamp(static_cast<int>(std::floor((raster.north_m - points[i].y) / cell)), 0, raster.height - 1);
    const std::size_t at = static_cast<std::size_t>(y) * raster.width + x;
    height_sum[at] += points[i].z;
    range_sum[at] += ranges[i];
    ++count[at];
  }
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  raster.height_m.assign(size, kNaN);
  raster.range_m.assign(size, kNaN);
  for (std::size_t at = 0; at < size; ++at) {
    if (count[at] == 0) continue;
    raster.height_m[at] = static_cast<float>(height_sum[at] / count[at]);
    raster.range_m[at] = static_cast<float>(range_sum[at] / count[at]);
  }
  raster.points = points.size();
  return raster;
}

void write_height_geotiff(const std::filesystem::path& path, const HeightRaster& raster,
                          const std::string& description) {
  GDALAllRegister();
  GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
  GDALDriver* cog = GetGDALDriverManager()->GetDriverByName("COG");
  if (!mem || !cog) throw RuntimeFailure("GDAL has no MEM or COG driver to write " + path.string());
  const int width = std::max(raster.width, 1), height = std::max(raster.height, 1);
  std::unique_ptr<GDALDataset> dataset(mem->Create("", width, height, 2, GDT_Float32, nullptr));
  double transform[6] = {raster.west_m, raster.cell_m, 0.0, raster.north_m, 0.0, -raster.cell_m};
  dataset->SetGeoTransform(transform);
  OGRSpatialReference srs;
  srs.importFromEPSG(raster.epsg);
  dataset->SetSpatialRef(&srs);
  dataset->SetMetadataItem("DESCRIPTION", description.c_str());
  const char* names[2] = {"height above the WGS 84 ellipsoid (m)", "range from the sensor (m)"};
  const std::vector<float>* bands[2] = {&raster.height_m, &raster.range_m};
  for (int b = 0; b < 2; ++b) {
    GDALRasterBand* band = dataset->GetRasterBand(b + 1);
    band->SetDescription(names[b]);
    band->SetNoDataValue(std::numeric_limits<double>::quiet_NaN());
    std::vector<float> values = bands[b]->empty() ? std::vector<float>(1, std::numeric_limits<float>::quiet_NaN()) : *bands[b];
    if (band->RasterIO(GF_Write, 0, 0, width, height, values.data(), width, height, GDT_Float32, 0, 0) != CE_None) {
      throw RuntimeFailure("GDAL cannot fill the raster for " + path.string());
    }
  }
  CPLStringList options;
  options.SetNameValue("COMPRESS", "DEFLATE");
  options.SetNameValue("PREDICTOR", "YES");
  std::unique_ptr<GDALDataset> written(cog->CreateCopy(path.c_str(), dataset.get(), FALSE, options.List(), nullptr, nullptr));
  if (!written) throw RuntimeFailure("GDAL cannot write " + path.string() + ": " + CPLGetLastErrorMsg());
  written.reset();
}

}  // namespace littoral::points
