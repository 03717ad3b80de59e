#pragma once
// The points of one flash-ladar frame (docs/outputs.md, "Point clouds"): one point per detected
// return of each detector, at the measured range along the detector's central ray (the pixel
// centre, geo/sensor_pose.hpp), in the CRS of a PointTransform. Without subsamples a detector
// has one return; with them its first, strongest and last (the same return once where they
// coincide), each numbered among all the detector's detected returns (LAS's return number and
// number of returns). Labels come from the ladar's images (ladar/ladar_images.hpp): the
// noise-free range, the measured irradiance, the dominant sample's material and incidence.
// Plain C++.

#include "geo/sensor_pose.hpp"
#include "ladar/ladar_images.hpp"
#include "points/point_crs.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace littoral::points {

struct LadarPoint {
  glm::dvec3 position{0.0};     // in the CRS
  double gps_time_s = 0.0;      // adjusted standard GPS time (gps_time.hpp)
  float range_m = 0.0f;         // measured
  float ideal_range_m = 0.0f;   // noise-free; NaN for a false alarm
  float intensity_w_m2 = 0.0f;  // measured, at the aperture (Gaussian noise can make it < 0)
  float incidence_deg = 0.0f;   // NaN for a false alarm
  float scan_angle_deg = 0.0f;  // the ray's angle right of the optical axis, in the image's rows
  std::uint16_t row = 0, column = 0;
  std::uint8_t return_number = 1, number_of_returns = 1;  // 1..15 (more returns count as 15)
  std::uint8_t classification = 1;                        // classification.hpp
  std::uint8_t material = 255;                            // 255: none
  std::int16_t boat = -1;                                 // the scene's boat index; -1: none
};

// What identifies a boat's returns: for each material code (0..255) the index of the boat
// whose part it is, -1 for codes that are not a boat's.
using BoatOfMaterial = std::vector<std::int16_t>;

std::vector<LadarPoint> ladar_points(const ladar::LadarImages& images,
                                     const geo::PinholeIntrinsics& intrinsics,
                                     const geo::SensorPose& pose, const PointTransform& crs,
                                     double gps_time_s, std::span<const std::int16_t> boat_of_material);

}  // namespace littoral::points
