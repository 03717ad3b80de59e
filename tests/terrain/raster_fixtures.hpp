#pragma once
// Small GeoTIFFs written by the tests themselves (synthetic values, real CRSs), and a direct
// GDAL sampler used as the independent reference for reprojected heights.

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace littoral::test {

struct RasterSpec {
  int width = 0;
  int height = 0;
  std::array<double, 6> geotransform{};
  std::string srs;  // empty: no CRS in the file
  GDALDataType type = GDT_Float32;
  std::optional<double> nodata;
  double scale = 1.0;
  double offset = 0.0;
  std::string unit;
};

inline void write_geotiff(const std::filesystem::path& path, const RasterSpec& spec,
                          std::vector<double> values) {
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  GDALDataset* dataset =
      driver->Create(path.c_str(), spec.width, spec.height, 1, spec.type, nullptr);
  dataset->SetGeoTransform(const_cast<double*>(spec.geotransform.data()));
  if (!spec.srs.empty()) {
    OGRSpatialReference srs;
    srs.SetFromUserInput(spec.srs.c_str());
    dataset->SetSpatialRef(&srs);
  }
  GDALRasterBand* band = dataset->GetRasterBand(1);
  if (spec.nodata) band->SetNoDataValue(*spec.nodata);
  if (spec.scale != 1.0) band->SetScale(spec.scale);
  if (spec.offset != 0.0) band->SetOffset(spec.offset);
  if (!spec.unit.empty()) band->SetUnitType(spec.unit.c_str());
  if (band->RasterIO(GF_Write, 0, 0, spec.width, spec.height, values.data(), spec.width,
                     spec.height, GDT_Float64, 0, 0) != CE_None) {
    throw std::runtime_error("cannot write test raster " + path.string());
  }
  GDALClose(dataset);
}

// Bilinear value of the raw pixels of band 1 of `path` at a WGS84 longitude/latitude, computed
// from GDAL's own coordinate transformation and pixel values (no warper involved).
class SourceSampler {
 public:
  explicit SourceSampler(const std::filesystem::path& path) {
    GDALAllRegister();
    dataset_.reset(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    dataset_->GetGeoTransform(geotransform_.data());
    if (!GDALInvGeoTransform(geotransform_.data(), inverse_.data())) {
      throw std::runtime_error("no inverse geotransform for " + path.string());
    }
    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReference source(*dataset_->GetSpatialRef());
    source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    transform_.reset(OGRCreateCoordinateTransformation(&wgs84, &source));
  }

  double bilinear(double lat_deg, double lon_deg) const {
    double x = lon_deg, y = lat_deg;
    transform_->Transform(1, &x, &y);
    const double u = inverse_[0] + x * inverse_[1] + y * inverse_[2] - 0.5;
    const double v = inverse_[3] + x * inverse_[4] + y * inverse_[5] - 0.5;
    const int c = static_cast<int>(std::floor(u)), r = static_cast<int>(std::floor(v));
    std::array<float, 4> p{};
    if (dataset_->GetRasterBand(1)->RasterIO(GF_Read, c, r, 2, 2, p.data(), 2, 2, GDT_Float32, 0,
                                             0) != CE_None) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    int has_nodata = 0;
    const double nodata = dataset_->GetRasterBand(1)->GetNoDataValue(&has_nodata);
    for (const float value : p) {
      if (has_nodata && value == nodata) return std::numeric_limits<double>::quiet_NaN();
    }
    const double fu = u - c, fv = v - r;
    return (1 - fv) * ((1 - fu) * p[0] + fu * p[1]) + fv * ((1 - fu) * p[2] + fu * p[3]);
  }

 private:
  struct Closer {
    void operator()(GDALDataset* dataset) const { GDALClose(dataset); }
  };
  std::unique_ptr<GDALDataset, Closer> dataset_;
  std::array<double, 6> geotransform_{};
  std::array<double, 6> inverse_{};
  std::unique_ptr<OGRCoordinateTransformation> transform_;
};

}  // namespace littoral::test
