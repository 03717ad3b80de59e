#pragma once
// What a scene asks of the ladar's point clouds (docs/scene-file.md, "[output]";
// docs/outputs.md): the file formats, the coordinate reference system of the points and the
// UTC instant of scene time 0 for their GPS time. Plain data.

#include <optional>
#include <string>

namespace littoral::points {

enum class CrsKind {
  kUtm,    // the UTM zone (or UPS cap) of the scene's anchor, z above the ellipsoid
  kEpsg,   // a CRS from the EPSG registry, through PROJ (a 2D projected CRS gets ellipsoidal z)
  kEcef,   // WGS 84 earth-centred, earth-fixed (EPSG:4978)
  kEnu,    // the scene's east-north-up tangent frame at the anchor
  kLocal,  // the scene's map frame: transverse Mercator at the anchor, z above the ellipsoid
};

struct CrsConfig {
  CrsKind kind = CrsKind::kUtm;
  int epsg = 0;  // with kEpsg
};

// "utm", "ecef", "enu", "local" or "EPSG:<code>" (any case); nullopt for anything else. Whether
// the code exists in the EPSG registry is PointTransform's check (point_crs.hpp).
std::optional<CrsConfig> parse_crs(const std::string& text);
std::string to_string(const CrsConfig& crs);

struct PointsConfig {
  bool las = false;  // LAS 1.4, point data record format 6
  bool ply = false;  // binary little-endian PLY
  CrsConfig crs;
  // UTC of scene time 0, "YYYY-MM-DDThh:mm:ssZ"; without it scene time t is GPS time
  // 1e9 s + t (adjusted standard GPS time t; 2011-09-14T01:46:25Z at t = 0).
  std::optional<std::string> epoch_utc;
  bool geotiff = false;  // output.geotiff: each frame's range as a height raster (height_raster.hpp)

  bool any() const { return las || ply; }
};

}  // namespace littoral::points
