#include "ladar/ladar_frame.hpp"

#include "core/check.hpp"
#include "core/parallel.hpp"
#include "lcc/material_class.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace littoral::ladar {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct SampleLabel {
  float material = kNaN;
  float incidence_deg = kNaN;
};

float incidence_deg(const glm::dvec3& direction, const glm::dvec3& normal) {
  const double cosine = std::clamp(std::abs(glm::dot(direction, normal)), 0.0, 1.0);
  return static_cast<float>(std::acos(cosine) * 180.0 / std::numbers::pi);
}

// The veil of puffs over sample `index`: dims its surface's signal and returns 1 with the veil's
// own return (and its label) written at `signal`, `label`, tagged `tag`; 0 without a veil there.
std::size_t add_veil(const SignalModel& model, const GBuffer& gbuffer, std::size_t index,
                     const SurfaceSample& s, double beam_w_sr, const FrameGeometry& frame,
                     SampleSignal& surface, SampleSignal* signal, SampleLabel* label,
                     std::size_t tag) {
  const double coverage = gbuffer.veil[4 * index + 3];
  if (!(coverage > 0.0)) return 0;
  const double clear = std::max(0.0, 1.0 - coverage);
  surface.laser_w_m2 *= clear * clear;
  surface.passive.sun *= clear, surface.passive.sky *= clear, surface.passive.emission *= clear;
  surface.passive_w_m2 = surface.passive.total();
  const SampleSignal veil = model.veil_sample(gbuffer.veil_range_m[index], s.direction,
                                              gbuffer.veil[4 * index + 2] / coverage, coverage,
                                              s.solid_angle_sr, beam_w_sr, frame);
  if (std::isnan(veil.range_m)) return 0;
  *signal = veil;
  signal->tag = static_cast<int>(tag);
  *label = {static_cast<float>(lcc::kPuffCode), 0.0f};
  return 1;
}

void allocate(EchoImages& echo, std::size_t detectors) {
  for (auto* image : {&echo.ideal_range_m, &echo.intensity, &echo.number, &echo.material, &echo.incidence_deg}) {
    image->assign(detectors, kNaN);
  }
}

void store(EchoImages& images, std::size_t pixel, const Echo& echo, std::span<const SampleLabel> labels) {
  images.ideal_range_m[pixel] = echo.ideal_range_m;
  images.intensity[pixel] = echo.intensity_w_m2;
  images.number[pixel] = static_cast<float>(echo.number);
  if (echo.tag < 0) return;
  images.material[pixel] = labels[static_cast<std::size_t>(echo.tag)].material;
  images.incidence_deg[pixel] = labels[static_cast<std::size_t>(echo.tag)].incidence_deg;
}

// The beam axis in the camera frame (x right, y up, z backwards), not normalised.
glm::dvec3 beam_axis_camera(const LadarConfig& config) {
  constexpr double kDegree = std::numbers::pi / 180.0;
  return {std::tan(config.beam_right_deg * kDegree), std::tan(config.beam_up_deg * kDegree), -1.0};
}

}  // namespace

FrameGeometry frame_geometry(const SignalModel& model, const geo::SensorPose& pose,
                             const glm::dvec3& sun_direction_enu) {
  FrameGeometry frame;
  frame.beam_axis_enu = glm::normalize(pose.camera_to_enu * beam_axis_camera(model.config()));
  frame.sensor_altitude_m = pose.geodetic.height_m;
  frame.sun_direction_enu = sun_direction_enu;
  return frame;
}

RandomKey frame_key(std::uint64_t seed, std::string_view sensor_name, std::uint64_t frame) {
  std::uint64_t stream = kLadarNoiseStream;  // FNV-1a of the name, on top of the ladar stream
  for (const char c : sensor_name) stream = (stream ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return RandomKey{seed, stream, frame, 0, 0};
}

geo::PinholeIntrinsics sample_grid(const geo::PinholeIntrinsics& detector, int subsamples) {
  return {detector.width_px * subsamples, detector.height_px * subsamples, detector.fov_x_deg,
          detector.distortion};
}

SampleOptics sample_optics(const SignalModel& model, const geo::PinholeIntrinsics& grid) {
  SampleOptics optics;
  optics.grid = grid;
  const std::size_t samples = static_cast<std::size_t>(grid.width_px) * grid.height_px;
  optics.beam_w_sr.resize(samples);
  optics.solid_angle_sr.resize(samples);
  const geo::SensorPose camera_frame;  // camera_to_enu the identity: directions in the camera frame
  const geo::PixelRays pixel_ray(grid, camera_frame);
  const GaussianBeam beam = model.beam(beam_axis_camera(model.config()));
  const double focal = grid.focal_length_px();
  parallel_for(static_cast<std::size_t>(grid.height_px), [&](std::size_t y) {
    for (int x = 0; x < grid.width_px; ++x) {
      const std::size_t index =
          y * static_cast<std::size_t>(grid.width_px) + static_cast<std::size_t>(x);
      const glm::dvec3 direction = pixel_ray(glm::dvec2(x + 0.5, static_cast<double>(y) + 0.5));
      const double cos_alpha = -direction.z;  // against the optical axis, -z
      optics.beam_w_sr[index] = beam.intensity_w_sr(direction);
      optics.solid_angle_sr[index] = cos_alpha * cos_alpha * cos_alpha / (focal * focal);
    }
  });
  return optics;
}

LadarImages simulate_ladar_frame(const SignalModel& model, const GBuffer& gbuffer,
                                 const geo::PinholeIntrinsics& detector,
                                 const geo::SensorPose& pose, const FrameGeometry& frame,
                                 const RandomKey& key) {
  const int n = detector.width_px > 0 ? gbuffer.width / detector.width_px : 0;
  return simulate_ladar_frame(model, gbuffer, detector,
                              sample_optics(model, sample_grid(detector, n)), pose, frame, key);
}

LadarImages simulate_ladar_frame(const SignalModel& model, const GBuffer& gbuffer,
                                 const geo::PinholeIntrinsics& detector, const SampleOptics& optics,
                                 const geo::SensorPose& pose, const FrameGeometry& frame,
                                 const RandomKey& key) {
  LITTORAL_CHECK(gbuffer.width % detector.width_px == 0 && gbuffer.width > 0,
                 "a G-buffer a whole number of detectors wide");
  const int n = gbuffer.width / detector.width_px;
  LITTORAL_CHECK(gbuffer.height == n * detector.height_px, "square subsamples");
  LITTORAL_CHECK(n >= 1 && n <= 8, "1 to 8 subsamples a side");
  const std::size_t samples = static_cast<std::size_t>(gbuffer.width) * gbuffer.height;
  LITTORAL_CHECK(gbuffer.range_m.size() == samples && gbuffer.surface.size() == 4 * samples,
                 "range and surface for every sample");
  const geo::PinholeIntrinsics grid = sample_grid(detector, n);
  LITTORAL_CHECK(optics.grid == grid && optics.beam_w_sr.size() == samples &&
                     optics.solid_angle_sr.size() == samples,
                 "sample optics of the G-buffer's grid");
  const FrameLight light = model.frame_light(frame);

  LadarImages images;
  images.subsamples = n;
  const std::size_t detectors = static_cast<std::size_t>(detector.width_px) * detector.height_px;
  for (auto* image : {&images.range_m, &images.intensity, &images.passive, &images.valid, &images.returns}) {
    image->assign(detectors, 0.0f);
  }
  allocate(images.chosen, detectors);
  if (n > 1) {
    for (auto* image : {&images.first_m, &images.strongest_m, &images.last_m}) {
      image->assign(detectors, 0.0f);
    }
    for (EchoImages* echo : {&images.first, &images.strongest, &images.last}) allocate(*echo, detectors);
  }
  const bool veiled = !gbuffer.veil.empty();
  LITTORAL_CHECK(!veiled || (gbuffer.veil.size() == 4 * samples && gbuffer.veil_range_m.size() == samples),
                 "a veil for every sample");
  const geo::PixelRays pixel_ray(grid, pose);
  std::vector<PassiveTerms> row_passive(static_cast<std::size_t>(detector.height_px));
  parallel_for(static_cast<std::size_t>(detector.height_px), [&](std::size_t row) {
    std::array<SampleSignal, 128> signals;  // a surface and a veil return per sample
    std::array<SampleLabel, 128> labels;
    for (int column = 0; column < detector.width_px; ++column) {
      std::size_t count = 0;
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          const int x = column * n + sx, y = static_cast<int>(row) * n + sy;
          const std::size_t index = static_cast<std::size_t>(y) * gbuffer.width + x;
          SurfaceSample s;
          s.range_m = gbuffer.range_m[index];
          s.direction = pixel_ray(glm::dvec2(x + 0.5, y + 0.5));
          const float* surface = &gbuffer.surface[4 * index];
          s.normal = glm::dvec3(surface[0], surface[1], surface[2]);
          const double length = glm::length(s.normal);
          s.normal = length > 0.0 ? s.normal / length : glm::dvec3(0.0, 0.0, 1.0);
          s.blend = lcc::surface_blend(gbuffer.surface, gbuffer.blend, index);
          s.solid_angle_sr = optics.solid_angle_sr[index];
          const double beam_w_sr = optics.beam_w_sr[index];
          labels[count] = {surface[3], incidence_deg(s.direction, s.normal)};
          signals[count] = model.sample(s, beam_w_sr, light);
          signals[count].tag = static_cast<int>(count);
          ++count;
          if (veiled) {
            count += add_veil(model, gbuffer, index, s, beam_w_sr, frame, signals[count - 1],
                              &signals[count], &labels[count], count);
          }
        }
      }
      const std::size_t pixel = row * detector.width_px + static_cast<std::size_t>(column);
      RandomKey detector_key = key;
      detector_key.b = pixel;
      const DetectorReading reading =
          model.detect(std::span<const SampleSignal>(signals.data(), count), detector_key);
      images.range_m[pixel] = reading.range_m;
      images.intensity[pixel] = reading.intensity_w_m2;
      images.passive[pixel] = reading.passive_w_m2;
      row_passive[row] += reading.passive;
      images.valid[pixel] = reading.valid ? 1.0f : 0.0f;
      images.returns[pixel] = static_cast<float>(reading.returns);
      if (!reading.valid) continue;
      store(images.chosen, pixel, reading.chosen, labels);
      if (n > 1) {
        images.first_m[pixel] = reading.first_m;
        images.strongest_m[pixel] = reading.strongest_m;
        images.last_m[pixel] = reading.last_m;
        store(images.first, pixel, reading.first, labels);
        store(images.strongest, pixel, reading.strongest, labels);
        store(images.last, pixel, reading.last, labels);
      }
    }
  });
  for (const PassiveTerms& terms : row_passive) images.passive_sum += terms;  // in row order
  return images;
}

}  // namespace littoral::ladar
