#pragma once
// Plain position and attitude records shared by the scene file and the scene frame (src/geo).
// Heights are above the WGS84 ellipsoid unless a name says otherwise.

namespace littoral {

// WGS84 geodetic position.
struct GeodeticPosition {
  double lat_deg = 0.0;   // [-90, 90]
  double lon_deg = 0.0;   // [-180, 180]
  double height_m = 0.0;  // above the ellipsoid
};

// Position in the scene frame: x east and y north on the transverse Mercator at the anchor,
// z the height above the ellipsoid (see geo/scene_frame.hpp).
struct LocalPosition {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
};

// Attitude relative to the local level frame at the body's own position (east, north, up).
struct Attitude {
  double heading_deg = 0.0;  // clockwise from true north, [0, 360)
  double pitch_deg = 0.0;    // nose up positive, [-90, 90]
  double roll_deg = 0.0;     // right side down positive, [-180, 180]
};

// A rectangle in the scene frame (metres, x east, y north).
struct LocalWindow {
  double x_min_m = 0.0;
  double y_min_m = 0.0;
  double x_max_m = 0.0;
  double y_max_m = 0.0;
};

}  // namespace littoral
