#include "points/point_crs.hpp"

#include "core/check.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "points/fitted_map.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <cpl_error.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <optional>
#include <vector>

namespace littoral::points {

struct PointTransform::Proj {
  OGRSpatialReference geographic;  // EPSG:4979, longitude, latitude, ellipsoidal height
  OGRSpatialReference target;
  std::unique_ptr<OGRCoordinateTransformation> transform;
  std::mutex mutex;  // a PROJ transformation is not to be used by two threads at once
};

namespace {

std::string wkt2(const OGRSpatialReference& srs) {
  char* text = nullptr;
  const char* options[] = {"FORMAT=WKT2_2019", "MULTILINE=NO", nullptr};
  if (srs.exportToWkt(&text, options) != OGRERR_NONE || text == nullptr) {
    CPLFree(text);
    throw RuntimeFailure("PROJ cannot write the points' CRS as WKT2");
  }
  std::string wkt(text);
  CPLFree(text);
  return wkt;
}

// The CRS with ellipsoidal height as its third axis where it has none of its own.
void promote_to_3d(OGRSpatialReference& srs) {
  if (srs.GetAxesCount() == 2) srs.PromoteTo3D(nullptr);
}

OGRSpatialReference from_epsg(int code, const std::string& what) {
  OGRSpatialReference srs;
  if (srs.importFromEPSG(code) != OGRERR_NONE) {
    throw InputError(what + ": EPSG:" + std::to_string(code) +
                     " is not in PROJ's EPSG registry (expected \"utm\", \"ecef\", \"enu\", "
                     "\"local\" or a known EPSG code)");
  }
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs;
}

std::string enu_wkt(const GeodeticPosition& anchor) {
  char text[512];
  std::snprintf(text, sizeof text,
                "ENGCRS[\"littoral ENU at %.9f N %.9f E %.3f m\",EDATUM[\"tangent plane to WGS 84 "
                "at the scene anchor\"],CS[Cartesian,3],AXIS[\"easting (E)\",east,ORDER[1]],"
                "AXIS[\"northing (N)\",north,ORDER[2]],AXIS[\"up (U)\",up,ORDER[3]],"
                "LENGTHUNIT[\"metre\",1]]",
                anchor.lat_deg, anchor.lon_deg, anchor.height_m);
  return text;
}

}  // namespace

bool crs_known(const CrsConfig& crs) {
  if (crs.kind != CrsKind::kEpsg) return true;
  OGRSpatialReference srs;
  CPLPushErrorHandler(CPLQuietErrorHandler);  // the caller says what was wrong
  const bool known = srs.importFromEPSG(crs.epsg) == OGRERR_NONE;
  CPLPopErrorHandler();
  return known;
}

PointTransform::PointTransform(const CrsConfig& crs, const geo::SceneFrame& frame)
    : crs_(crs), frame_(frame) {
  const GeodeticPosition& a = frame.anchor();
  std::vector<double> rotation(9);  // row-major, ENU at the anchor to ECEF
  GeographicLib::Geocentric::WGS84().Forward(a.lat_deg, a.lon_deg, a.height_m, anchor_ecef_.x, anchor_ecef_.y,
                                             anchor_ecef_.z, rotation);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) enu_to_ecef_[c][r] = rotation[static_cast<std::size_t>(3 * r + c)];
  }
  switch (crs.kind) {
    case CrsKind::kUtm: {
      utm_zone_ = GeographicLib::UTMUPS::StandardZone(a.lat_deg, a.lon_deg);
      north_ = a.lat_deg >= 0.0;
      const int code = utm_zone_ == GeographicLib::UTMUPS::UPS ? (north_ ? 32661 : 32761)
                                                               : (north_ ? 32600 : 32700) + utm_zone_;
      OGRSpatialReference srs = from_epsg(code, "output.points_crs");
      promote_to_3d(srs);
      wkt_ = wkt2(srs);
      name_ = "EPSG:" + std::to_string(code);
      break;
    }
    case CrsKind::kEcef:
      wkt_ = wkt2(from_epsg(4978, "output.points_crs"));
      name_ = "EPSG:4978";
      break;
    case CrsKind::kEnu:
      wkt_ = enu_wkt(a);
      name_ = "ENU at the scene anchor";
      break;
    case CrsKind::kLocal: {
      OGRSpatialReference srs;
      if (srs.importFromProj4(frame.proj_definition().c_str()) != OGRERR_NONE) {
        throw RuntimeFailure("PROJ cannot read the scene's map frame " + frame.proj_definition());
      }
      promote_to_3d(srs);
      wkt_ = wkt2(srs);
      name_ = "the scene's map frame " + frame.proj_definition();
      break;
    }
    case CrsKind::kEpsg: {
      proj_ = std::make_unique<Proj>();
      proj_->target = from_epsg(crs.epsg, "output.points_crs");
      geographic_ = proj_->target.IsGeographic();
      promote_to_3d(proj_->target);
      proj_->geographic = from_epsg(4979, "output.points_crs");
      proj_->transform.reset(OGRCreateCoordinateTransformation(&proj_->geographic, &proj_->target));
      if (!proj_->transform) {
        throw InputError("output.points_crs: PROJ has no transformation from WGS 84 to EPSG:" +
                         std::to_string(crs.epsg));
      }
      wkt_ = wkt2(proj_->target);
      name_ = "EPSG:" + std::to_string(crs.epsg);
      break;
    }
  }
}

PointTransform::~PointTransform() = default;
PointTransform::PointTransform(PointTransform&&) noexcept = default;

void PointTransform::transform(std::span<glm::dvec3> points) const {
  const bool affine = crs_.kind == CrsKind::kEnu || crs_.kind == CrsKind::kEcef;
  if (affine || points.size() < kFitMinimum) return transform_exactly(points);
  const double horizontal = geographic_ ? kFitTolerance_deg : kFitTolerance_m;
  const std::optional<FittedMap> fitted = FittedMap::fit(
      [this](std::span<glm::dvec3> p) { transform_exactly(p); }, points, {horizontal, horizontal, kFitTolerance_m});
  if (!fitted) return transform_exactly(points);
  constexpr std::size_t kChunk = 4096;
  parallel_for((points.size() + kChunk - 1) / kChunk, [&](std::size_t c) {
    for (std::size_t i = c * kChunk; i < std::min(points.size(), (c + 1) * kChunk); ++i) points[i] = (*fitted)(points[i]);
  });
}

void PointTransform::transform_exactly(std::span<glm::dvec3> points) const {
  if (crs_.kind == CrsKind::kEnu) return;
  constexpr std::size_t kChunk = 256;  // an exact transform costs about a microsecond
  const std::size_t chunks = (points.size() + kChunk - 1) / kChunk;
  if (crs_.kind != CrsKind::kEpsg) {
    parallel_for(chunks, [&](std::size_t c) {
      for (std::size_t i = c * kChunk; i < std::min(points.size(), (c + 1) * kChunk); ++i) points[i] = (*this)(points[i]);
    });
    return;
  }
  LITTORAL_CHECK(points.size() < 2147483647u, "fewer than 2^31 points a frame");
  std::vector<double> x(points.size()), y(points.size()), z(points.size());
  parallel_for(chunks, [&](std::size_t c) {
    for (std::size_t i = c * kChunk; i < std::min(points.size(), (c + 1) * kChunk); ++i) {
      const GeodeticPosition g = frame_.enu_to_geodetic(points[i]);
      x[i] = g.lon_deg;
      y[i] = g.lat_deg;
      z[i] = g.height_m;
    }
  });
  const std::lock_guard lock(proj_->mutex);
  if (!points.empty() && !proj_->transform->Transform(static_cast<int>(points.size()), x.data(), y.data(), z.data())) {
    throw RuntimeFailure("PROJ cannot transform the points to " + name_);
  }
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {x[i], y[i], z[i]};
}

glm::dvec3 PointTransform::operator()(const glm::dvec3& enu_m) const {
  if (crs_.kind == CrsKind::kEnu) return enu_m;
  if (crs_.kind == CrsKind::kEcef) return anchor_ecef_ + enu_to_ecef_ * enu_m;
  const GeodeticPosition g = frame_.enu_to_geodetic(enu_m);
  switch (crs_.kind) {
    case CrsKind::kLocal: {
      const LocalPosition local = frame_.to_local(g);
      return {local.x_m, local.y_m, local.z_m};
    }
    case CrsKind::kUtm: {
      int zone = 0;
      bool north = north_;
      double x = 0.0, y = 0.0;
      GeographicLib::UTMUPS::Forward(g.lat_deg, g.lon_deg, zone, north, x, y, utm_zone_);
      return {x, y, g.height_m};
    }
    default: break;
  }
  double x = g.lon_deg, y = g.lat_deg, z = g.height_m;
  const std::lock_guard lock(proj_->mutex);
  if (!proj_->transform->Transform(1, &x, &y, &z)) {
    throw RuntimeFailure("PROJ cannot transform a point to " + name_);
  }
  return {x, y, z};
}

}  // namespace littoral::points
