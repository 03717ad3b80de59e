#pragma once
// The coordinates of ladar points in the CRS a scene asks for (points_config.hpp), and that CRS
// as OGC WKT2 (ISO 19162:2019) for the files' headers. From the scene's ENU frame through the
// geodetic position (geo/scene_frame.hpp): UTM with GeographicLib (Karney 2011, exact to
// nanometres within a zone), ECEF and the map frame exactly, other EPSG CRSs through PROJ
// (GDAL's OGRCoordinateTransformation from EPSG:4979). Heights are ellipsoidal wherever the
// CRS has no vertical axis of its own (its WKT is promoted to 3D so that readers know).

#include "geo/scene_frame.hpp"
#include "points/points_config.hpp"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <memory>
#include <span>
#include <string>

namespace littoral::points {

// Whether PROJ knows the CRS (always, but for an EPSG code outside its registry).
bool crs_known(const CrsConfig& crs);

// Safe to use from several threads at once.
class PointTransform {
 public:
  // Throws InputError naming `crs` when PROJ does not know its EPSG code.
  PointTransform(const CrsConfig& crs, const geo::SceneFrame& frame);
  ~PointTransform();
  PointTransform(PointTransform&&) noexcept;
  PointTransform& operator=(PointTransform&&) = delete;

  // A point given in the scene's ENU frame, in the CRS: easting, northing, height for projected
  // CRSs; longitude, latitude (degrees), height for a geographic one; X, Y, Z for ECEF and ENU.
  glm::dvec3 operator()(const glm::dvec3& enu_m) const;
  // The same for many points in place, on every core. For the CRSs that are not an affine map
  // of ENU, a frame's worth of points (kFitMinimum or more) goes through a FittedMap of the
  // exact transform over their extent, checked to kFitTolerance (fitted_map.hpp), and through the
  // exact transform (PROJ in one call for all of them) where that check fails.
  void transform(std::span<glm::dvec3> enu_m) const;
  static constexpr std::size_t kFitMinimum = 4096;
  static constexpr double kFitTolerance_m = 1e-5;         // a fifth of the LAS files' half step
  static constexpr double kFitTolerance_deg = 1e-10;      // 11 um of latitude
  // The exact transform of every point, whatever their number.
  void transform_exactly(std::span<glm::dvec3> enu_m) const;

  const std::string& wkt() const { return wkt_; }
  const std::string& name() const { return name_; }  // "EPSG:32630", "ENU at ..."
  bool geographic() const { return geographic_; }    // degrees in x and y

 private:
  struct Proj;
  CrsConfig crs_;
  const geo::SceneFrame& frame_;
  int utm_zone_ = 0;
  bool north_ = true;
  std::string wkt_, name_;
  bool geographic_ = false;
  std::unique_ptr<Proj> proj_;
  glm::dvec3 anchor_ecef_{0.0};
  glm::dmat3 enu_to_ecef_{1.0};  // ENU is ECEF turned and moved: an exact affine map
};

}  // namespace littoral::points
