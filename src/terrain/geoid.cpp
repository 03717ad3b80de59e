#include "terrain/geoid.hpp"

#include "core/error.hpp"
#include "terrain/detail/gdal_support.hpp"

#include <cpl_string.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

namespace littoral::terrain {

Egm96Geoid Egm96Geoid::load() {
  detail::ensure_gdal_registered();
  const CPLStringList paths(OSRGetPROJSearchPaths());
  for (int i = 0; i < paths.size(); ++i) {
    const std::filesystem::path candidate = std::filesystem::path(paths[i]) / "egm96_15.gtx";
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error)) return load(candidate.string());
  }
  throw RuntimeFailure(
      "the EGM96 geoid grid egm96_15.gtx is not on PROJ's search path; install the Debian "
      "package proj-data, or give terrain.height_offset_m instead of vertical_datum = \"egm96\"");
}

std::shared_ptr<const Egm96Geoid> Egm96Geoid::shared() {
  static const std::shared_ptr<const Egm96Geoid> grid = std::make_shared<const Egm96Geoid>(load());
  return grid;
}

Egm96Geoid Egm96Geoid::load(const std::string& path) {
  detail::DatasetPtr dataset = detail::open_raster(path);
  std::array<double, 6> gt{};
  if (dataset->GetGeoTransform(gt.data()) != CE_None || gt[2] != 0.0 || gt[4] != 0.0 ||
      std::abs(gt[1] + gt[5]) > 1e-12) {
    throw DataError(path, "is not a north-up grid with square cells");
  }
  Egm96Geoid geoid;
  geoid.path_ = path;
  geoid.columns_ = dataset->GetRasterXSize();
  geoid.rows_ = dataset->GetRasterYSize();
  geoid.spacing_deg_ = gt[1];
  geoid.lon0_deg_ = gt[0] + 0.5 * gt[1];
  geoid.lat0_deg_ = gt[3] + 0.5 * gt[5];
  geoid.undulations_m_.resize(static_cast<std::size_t>(geoid.columns_) * geoid.rows_);
  detail::GdalErrorCapture errors;
  if (dataset->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, geoid.columns_, geoid.rows_,
                                          geoid.undulations_m_.data(), geoid.columns_,
                                          geoid.rows_, GDT_Float32, 0, 0) != CE_None) {
    throw DataError(path, "cannot be read: " + errors.text());
  }
  return geoid;
}

double Egm96Geoid::undulation_m(double lat_deg, double lon_deg) const {
  const double u_raw = (lon_deg - lon0_deg_) / spacing_deg_;
  const double columns_per_turn = 360.0 / spacing_deg_;
  const double u = u_raw - columns_per_turn * std::floor(u_raw / columns_per_turn);
  const double v = std::clamp((lat0_deg_ - lat_deg) / spacing_deg_, 0.0, rows_ - 1.0);
  const int c0 = static_cast<int>(u) % columns_;
  const int c1 = (c0 + 1) % columns_;  // wraps across the antimeridian
  const int r0 = std::min(static_cast<int>(v), rows_ - 2);
  const double fu = u - std::floor(u), fv = v - r0;
  auto at = [this](int column, int row) {
    return static_cast<double>(
        undulations_m_[static_cast<std::size_t>(row) * columns_ + static_cast<std::size_t>(column)]);
  };
  const double top = (1.0 - fu) * at(c0, r0) + fu * at(c1, r0);
  const double bottom = (1.0 - fu) * at(c0, r0 + 1) + fu * at(c1, r0 + 1);
  return (1.0 - fv) * top + fv * bottom;
}

}  // namespace littoral::terrain
