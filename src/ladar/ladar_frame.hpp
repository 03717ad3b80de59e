#pragma once
// One flash-ladar frame from the renderer's G-buffer: the G-buffer holds, at
// n x n samples per detector, the range, unit normal and class of the surface each sample's
// pinhole ray meets; every sample gets its exact direction and focal-plane solid angle
// Omega = cos^3(alpha) / f^2 (alpha off the optical axis, f the sample grid's focal length in
// pixels), the signal model turns it into laser and passive irradiance, and each detector
// gathers its samples into returns and detects them (signal_model.hpp). Deterministic: the
// noise of a detector depends on (seed, sensor, frame, pixel) only, whatever the thread count.

#include "geo/sensor_pose.hpp"
#include "ladar/signal_model.hpp"
#include "ladar/ladar_images.hpp"

#include <span>
#include <string_view>
#include <vector>

namespace littoral::ladar {

struct GBuffer {
  int width = 0;   // samples: detector width x subsamples
  int height = 0;
  std::span<const float> range_m;  // width x height, rows from the top; NaN: nothing seen
  std::span<const float> surface;  // 4 per sample: normal ENU x, y, z and the class code
  std::span<const float> blend;    // 4 per sample (lcc/surface_blend.hpp); empty: one class
  // The puffs in front (render/puff_pass.hpp); empty: none. 4 per sample (premultiplied infrared
  // sources and laser reflectance, coverage) and their range: each sample with coverage A gets a
  // second return from the veil (SignalModel::veil_sample, labelled lcc::kPuffCode) and its
  // surface is dimmed, so dense spray is a first return and thin smoke only dims the ground.
  std::span<const float> veil;
  std::span<const float> veil_range_m;
};

// The beam axis (boresight turned by the configured offsets) and the sensor's altitude.
FrameGeometry frame_geometry(const SignalModel& model, const geo::SensorPose& pose,
                             const glm::dvec3& sun_direction_enu);

// The key of a sensor's frame: the scene seed, a stream from the sensor name, the frame number.
RandomKey frame_key(std::uint64_t seed, std::string_view sensor_name, std::uint64_t frame);

// What each sample of a sample grid keeps from frame to frame, fixed in the sensor's own frame:
// the beam's intensity toward it (its angle off the beam axis does not depend on the pose) and
// its solid angle. Built once per sensor and grid, it saves every sample an atan2 and an exp a
// frame.
struct SampleOptics {
  geo::PinholeIntrinsics grid;    // the samples' grid (sample_grid)
  std::vector<double> beam_w_sr;  // one a sample, rows from the top
  std::vector<double> solid_angle_sr;
};
SampleOptics sample_optics(const SignalModel& model, const geo::PinholeIntrinsics& grid);

// `detector`: the sensor's intrinsics; the G-buffer must be subsamples times its size, and
// `optics` of its grid (the detector's intrinsics at subsamples times its pixels).
LadarImages simulate_ladar_frame(const SignalModel& model, const GBuffer& gbuffer,
                                 const geo::PinholeIntrinsics& detector, const SampleOptics& optics,
                                 const geo::SensorPose& pose, const FrameGeometry& frame,
                                 const RandomKey& key);
// The same with the grid's optics worked out for this frame alone.
LadarImages simulate_ladar_frame(const SignalModel& model, const GBuffer& gbuffer,
                                 const geo::PinholeIntrinsics& detector,
                                 const geo::SensorPose& pose, const FrameGeometry& frame,
                                 const RandomKey& key);
// The sample grid of a G-buffer `subsamples` times the detector's size.
geo::PinholeIntrinsics sample_grid(const geo::PinholeIntrinsics& detector, int subsamples);

}  // namespace littoral::ladar
