#include "terrain/detail/gdal_support.hpp"

#include "core/error.hpp"

#include <cpl_error.h>

#include <mutex>

namespace littoral::terrain::detail {

void ensure_gdal_registered() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

GdalErrorCapture::GdalErrorCapture() { CPLPushErrorHandlerEx(&GdalErrorCapture::handle, this); }

GdalErrorCapture::~GdalErrorCapture() { CPLPopErrorHandler(); }

void CPL_STDCALL GdalErrorCapture::handle(CPLErr level, CPLErrorNum /*number*/,
                                          const char* message) {
  if (level == CE_Debug) return;
  auto* self = static_cast<GdalErrorCapture*>(CPLGetErrorHandlerUserData());
  self->messages_.emplace_back(message);
}

std::string GdalErrorCapture::text() const {
  std::string joined;
  for (const std::string& message : messages_) {
    if (!joined.empty()) joined += "; ";
    joined += message;
  }
  return joined;
}

DatasetPtr open_raster(const std::string& path) {
  ensure_gdal_registered();
  GdalErrorCapture errors;
  DatasetPtr dataset(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!dataset) {
    const std::string reason = errors.text();
    throw DataError(path, "cannot be read as a raster" + (reason.empty() ? "" : ": " + reason));
  }
  return dataset;
}

OGRSpatialReference traditional_srs(const std::string& definition, const std::string& path,
                                    const char* what) {
  OGRSpatialReference srs;
  if (srs.SetFromUserInput(definition.c_str()) != OGRERR_NONE) {
    throw DataError(path, std::string(what) + " '" + definition + "' is not a CRS GDAL understands");
  }
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

}  // namespace littoral::terrain::detail
