#pragma once
// EGM96 geoid undulation N (height of the geoid above the WGS84 ellipsoid), for DEMs whose
// heights are orthometric: h_ellipsoid = H_orthometric + N. Reads PROJ's 15-arc-minute grid
// egm96_15.gtx (Debian package proj-data) and interpolates it bilinearly, which agrees with the
// full-resolution model to about 0.1-0.5 m (NGA's note on the 15' grid).

#include <memory>
#include <string>
#include <vector>

namespace littoral::terrain {

class Egm96Geoid {
 public:
  // Finds egm96_15.gtx on PROJ's search path; RuntimeFailure when it is not installed.
  static Egm96Geoid load();
  static Egm96Geoid load(const std::string& path);
  // load()'s grid, read once per process (4 MB, some 50 ms through GDAL) and shared by every
  // level store and DEM reader after; thread-safe. A failed read is retried at the next call.
  static std::shared_ptr<const Egm96Geoid> shared();

  // Undulation in metres at a latitude in [-90, 90] and any longitude (degrees).
  double undulation_m(double lat_deg, double lon_deg) const;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int columns_ = 0;
  int rows_ = 0;
  double lon0_deg_ = 0.0;  // longitude of column 0's centre
  double lat0_deg_ = 0.0;  // latitude of row 0's centre
  double spacing_deg_ = 0.0;
  std::vector<float> undulations_m_;
};

}  // namespace littoral::terrain
