#pragma once
// What a frame's sidecar says about its flash ladar: every parameter as configured, what the
// model derives from them (peak power, beam width and intensity, range resolution, the sun's
// in-band irradiance, the detection range of a reference target) and the frame's detection
// statistics: deterministic, like the rest of the sidecar (timings go to --timings). Plain C++.

#include "geo/sensor_pose.hpp"
#include "ladar/signal_model.hpp"
#include "ladar/ladar_images.hpp"

#include <nlohmann/json.hpp>

#include <optional>

namespace littoral::ladar {

struct LadarTimings {
  double gbuffer_ms = 0.0;  // the extra G-buffer draw of subsampled ladars (0 otherwise)
  double signal_ms = 0.0;   // signal model, noise and detection
  double total_ms = 0.0;
};

// The on-axis detection range of a Lambertian plate of `reflectance` at normal incidence
// filling the centre pixel (solid angle 1 / f^2), from the sensor's altitude.
std::optional<double> reference_detection_range_m(const SignalModel& model,
                                                  const geo::PinholeIntrinsics& detector,
                                                  double sensor_altitude_m,
                                                  double reflectance = 0.3);

nlohmann::json ladar_record(const SignalModel& model, const geo::PinholeIntrinsics& detector,
                            const FrameGeometry& frame, const LadarImages& images);

}  // namespace littoral::ladar
