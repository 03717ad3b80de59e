#pragma once
// GDAL plumbing shared by the terrain readers: one-time driver registration, capture of GDAL's
// error messages into our DataError, and owning handles.

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <memory>
#include <string>
#include <vector>

namespace littoral::terrain::detail {

void ensure_gdal_registered();

// Collects the CPLError messages raised on this thread while it lives, instead of printing them.
class GdalErrorCapture {
 public:
  GdalErrorCapture();
  ~GdalErrorCapture();
  GdalErrorCapture(const GdalErrorCapture&) = delete;
  GdalErrorCapture& operator=(const GdalErrorCapture&) = delete;

  // The captured failures and warnings, "; "-separated; empty when there were none.
  std::string text() const;

 private:
  static void CPL_STDCALL handle(CPLErr level, CPLErrorNum number, const char* message);
  std::vector<std::string> messages_;
};

struct DatasetCloser {
  void operator()(GDALDataset* dataset) const { GDALClose(GDALDataset::ToHandle(dataset)); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

// Opens a raster read-only; throws DataError naming the path and GDAL's reason.
DatasetPtr open_raster(const std::string& path);

// Spatial reference with x = easting/longitude, y = northing/latitude whatever the CRS says.
OGRSpatialReference traditional_srs(const std::string& definition, const std::string& path,
                                    const char* what);

}  // namespace littoral::terrain::detail
