#pragma once
// What every pass of a frame shares: the sensor's view (intrinsics, pose, clip distances, the
// frame's scene time and whether the G-buffer is read back), the lighting (sun, sky gradient or
// cubemap, haze) and the frame's timings. Plain data; no GL calls.

#include "geo/sensor_pose.hpp"

#include <glm/vec3.hpp>

#include <chrono>
#include <cstdint>

namespace littoral::render {

struct SensorView {
  geo::PinholeIntrinsics intrinsics;
  geo::SensorPose pose;
  double near_m = 1.0;
  double max_range_m = 1.0e5;
  bool read_surface = false;  // read the G-buffer's surface attachment back (the ladar pass)
  double time_s = 0.0;        // scene time of the frame (the sea's waves)
};

struct Lighting {
  glm::dvec3 sun_direction_enu{0.0, 0.0, 1.0};  // unit vector towards the sun
  glm::vec3 horizon_radiance{0.55f, 0.62f, 0.75f};
  glm::vec3 zenith_radiance{0.18f, 0.30f, 0.60f};
  double visibility_m = 80000.0;  // meteorological range of the haze (clear air)
  // A cubemap of the visual sky (radiometry/sky_map.hpp faces, RGB linear, not owned): the sky
  // behind the terrain and what water reflects; 0: the gradient from horizon to zenith. A GL
  // texture name (GLuint), kept as a plain integer so that this header needs no GL.
  std::uint32_t sky_map = 0;
};

// Towards the sun in the anchor's ENU frame: (sin az cos el, cos az cos el, sin el), azimuth
// clockwise from true north, elevation above the horizon, degrees.
glm::dvec3 sun_direction_enu(double azimuth_deg, double elevation_deg);

struct FrameTimings {
  double cpu_ms = 0.0;        // CPU: camera-relative vertices (reference) or level updates
                              // (clipmap), with their upload
  double draw_ms = 0.0;       // every pass's draws, finished (glFinish)
  double read_back_ms = 0.0;  // attachments to host memory
  double total_ms() const { return cpu_ms + draw_ms + read_back_ms; }
};

inline double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace littoral::render
