// A ladar frame from a synthetic G-buffer: the beam profile recovered from the image of a flat
// Lambertian wall (least-squares fit of the Gaussian width), the focal-plane solid angles
// summing to the field of view's, mixed pixels at an edge giving first and last returns, and
// a frame equal to its detectors evaluated one by one, and the same bits on one, two and four
// threads.

#include "ladar/ladar_frame.hpp"

#include "core/parallel.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <numbers>
#include <vector>

namespace littoral::ladar {
namespace {

// A camera with a flash ladar, as a scene's sensor holds them.
struct LadarSensor : geo::CameraConfig {
  std::string name;
  std::optional<LadarConfig> ladar;
};

constexpr double kPi = std::numbers::pi;

LadarSensor wall_sensor(int subsamples) {
  LadarSensor sensor;
  sensor.name = "flash";
  sensor.width_px = 48;
  sensor.height_px = 36;
  sensor.fov_x_deg = 12.0;
  sensor.near_m = 1.0;
  sensor.max_range_m = 5000.0;
  sensor.attitude = {0.0, 0.0, 0.0};  // looking north, level
  LadarConfig ladar;
  ladar.extinction_per_km = 0.0;
  ladar.noise_sigma_w_m2 = 0.0;
  ladar.range_sigma_m = 0.0;
  ladar.threshold_w_m2 = 0.0;
  ladar.subsamples = subsamples;
  sensor.ladar = ladar;
  return sensor;
}

struct Scene {
  LadarSensor sensor;
  geo::PinholeIntrinsics detector;
  geo::SensorPose pose;
  std::vector<float> range, surface;
};

// A wall facing the sensor at `distance` (north), optionally only where x > 0 with a second
// wall `step` metres farther beyond the edge.
Scene wall(int subsamples, double distance, double step = 0.0) {
  Scene s;
  s.sensor = wall_sensor(subsamples);
  s.detector = geo::intrinsics_of(s.sensor);
  s.pose.camera_to_enu = geo::camera_axes_in_level_frame(s.sensor.attitude);
  const geo::PinholeIntrinsics grid{s.detector.width_px * subsamples,
                                    s.detector.height_px * subsamples, s.detector.fov_x_deg};
  for (int y = 0; y < grid.height_px; ++y) {
    for (int x = 0; x < grid.width_px; ++x) {
      const glm::dvec3 d = geo::pixel_ray(grid, s.pose, glm::dvec2(x + 0.5, y + 0.5));
      const double plane = (step > 0.0 && d.x > 0.0) ? distance + step : distance;
      s.range.push_back(static_cast<float>(plane / d.y));
      s.surface.insert(s.surface.end(), {0.0f, -1.0f, 0.0f, 255.0f});
    }
  }
  return s;
}

// The edge of wall(), 2 x 2 subsamples, with intensity and range noise and a threshold.
Scene noisy_edge() {
  Scene s = wall(2, 300.0, 10.0);
  s.sensor.ladar->noise_sigma_w_m2 = 1e-7;
  s.sensor.ladar->range_sigma_m = 0.2;
  s.sensor.ladar->threshold_w_m2 = 2e-7;
  return s;
}

ladar::LadarImages simulate(const Scene& s, const SignalModel& model) {
  const GBuffer gbuffer{s.detector.width_px * s.sensor.ladar->subsamples,
                        s.detector.height_px * s.sensor.ladar->subsamples, s.range, s.surface, {}, {}, {}};
  const FrameGeometry frame = frame_geometry(model, s.pose, glm::dvec3(0.0, 0.0, -1.0));
  return simulate_ladar_frame(model, gbuffer, s.detector, s.pose, frame, frame_key(1, "flash", 0));
}

TEST(LadarFrameTest, BeamProfileIsRecoveredFromAWallImage) {
  const Scene s = wall(1, 200.0);
  const SignalModel model(s.sensor, *s.sensor.ladar, lcc::MaterialTable::builtin());
  const ladar::LadarImages images = simulate(s, model);
  // For each detector: intensity R^2 / (cos(incidence) Omega rho / pi) is I(phi); fit
  // ln I = ln I0 - phi^2 / (2 sigma^2) by least squares over the image.
  const double focal = s.detector.focal_length_px();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int count = 0;
  for (int y = 0; y < s.detector.height_px; ++y) {
    for (int x = 0; x < s.detector.width_px; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * s.detector.width_px + x;
      ASSERT_EQ(images.valid[p], 1.0f);
      const glm::dvec3 d = geo::pixel_ray(s.detector, s.pose, glm::dvec2(x + 0.5, y + 0.5));
      const double cos_alpha = d.y, range = images.range_m[p];
      EXPECT_NEAR(range, 200.0 / cos_alpha, 2e-4);
      const double omega = std::pow(cos_alpha, 3) / (focal * focal);
      const double intensity = images.intensity[p] * range * range / (cos_alpha * omega * 0.3 / kPi);
      const double phi = std::acos(std::clamp(d.y, -1.0, 1.0));
      sx += phi * phi;
      sy += std::log(intensity);
      sxx += phi * phi * phi * phi;
      sxy += phi * phi * std::log(intensity);
      ++count;
    }
  }
  const double slope = (count * sxy - sx * sy) / (count * sxx - sx * sx);
  const double sigma = std::sqrt(-1.0 / (2.0 * slope));
  EXPECT_NEAR(sigma / model.beam_sigma_rad(), 1.0, 1e-4);
  EXPECT_NEAR(model.beam_sigma_rad(), 12.0 / 6.0 * kPi / 180.0, 1e-15);  // fov / 6 by default
}

TEST(LadarFrameTest, SolidAnglesSumToTheFieldOfView) {
  // Omega = cos^3 / f^2 per pixel sums to the pyramid's solid angle 4 asin(sin a sin b).
  const LadarSensor sensor = wall_sensor(1);
  geo::PinholeIntrinsics grid = geo::intrinsics_of(sensor);
  grid.width_px = 480;
  grid.height_px = 360;
  geo::SensorPose pose;
  pose.camera_to_enu = geo::camera_axes_in_level_frame(sensor.attitude);
  const double f = grid.focal_length_px();
  double total = 0.0;
  for (int y = 0; y < grid.height_px; ++y) {
    for (int x = 0; x < grid.width_px; ++x) {
      const double c = geo::pixel_ray(grid, pose, glm::dvec2(x + 0.5, y + 0.5)).y;
      total += c * c * c / (f * f);
    }
  }
  const double a = std::atan(0.5 * grid.width_px / f), b = std::atan(0.5 * grid.height_px / f);
  EXPECT_NEAR(total, 4.0 * std::asin(std::sin(a) * std::sin(b)), 1e-6 * total);
}

TEST(LadarFrameTest, MixedPixelsAtAnEdgeReportFirstAndLastReturns) {
  const Scene s = wall(4, 200.0, 30.0);
  const SignalModel model(s.sensor, *s.sensor.ladar, lcc::MaterialTable::builtin());
  const ladar::LadarImages images = simulate(s, model);
  ASSERT_TRUE(images.has_returns());
  const int w = s.detector.width_px, y = s.detector.height_px / 2;
  // The edge (x = 0) falls between columns w/2 - 1 and w/2: wholly one wall on either side.
  const std::size_t left = static_cast<std::size_t>(y) * w + w / 2 - 2, right = left + 3;
  EXPECT_NEAR(images.first_m[left], images.last_m[left], 1e-3);
  EXPECT_NEAR(images.first_m[right], images.last_m[right], 1e-3);
  EXPECT_NEAR(images.first_m[right] - images.first_m[left], 30.0, 0.1);
  // Detectors straddling no edge here; shift the edge inside a detector to see both returns.
  const Scene shifted = [&] {
    Scene t = wall(4, 200.0, 0.0);
    const int gw = w * 4;
    for (int gy = 0; gy < s.detector.height_px * 4; ++gy) {
      for (int gx = gw / 2 + 2; gx < gw; ++gx) t.range[static_cast<std::size_t>(gy) * gw + gx] += 30.0f;
    }
    return t;
  }();
  const ladar::LadarImages mixed = simulate(shifted, model);
  const std::size_t straddle = static_cast<std::size_t>(y) * w + w / 2;
  EXPECT_NEAR(mixed.first_m[straddle], 200.0, 0.1);
  EXPECT_NEAR(mixed.last_m[straddle], 230.0, 0.1);
  EXPECT_EQ(mixed.range_m[straddle], mixed.first_m[straddle]);
  // The near wall holds 3/4 of the samples and is nearer: it is the strongest.
  EXPECT_EQ(mixed.strongest_m[straddle], mixed.first_m[straddle]);
}

TEST(LadarFrameTest, FrameEqualsDetectorsEvaluatedOneByOne) {
  const Scene s = noisy_edge();
  const SignalModel model(s.sensor, *s.sensor.ladar, lcc::MaterialTable::builtin());
  const ladar::LadarImages images = simulate(s, model);
  const FrameGeometry frame = frame_geometry(model, s.pose, glm::dvec3(0.0, 0.0, -1.0));
  const GaussianBeam beam = model.beam(frame.beam_axis_enu);
  const geo::PinholeIntrinsics grid{s.detector.width_px * 2, s.detector.height_px * 2, 12.0};
  const double f = grid.focal_length_px();
  for (int y = 0; y < s.detector.height_px; y += 7) {
    for (int x = 0; x < s.detector.width_px; x += 5) {
      std::vector<SampleSignal> signals;
      for (int sy = 0; sy < 2; ++sy) {
        for (int sx = 0; sx < 2; ++sx) {
          const int gx = 2 * x + sx, gy = 2 * y + sy;
          SurfaceSample sample;
          sample.range_m = s.range[static_cast<std::size_t>(gy) * grid.width_px + gx];
          sample.direction = geo::pixel_ray(grid, s.pose, glm::dvec2(gx + 0.5, gy + 0.5));
          sample.normal = glm::dvec3(0.0, -1.0, 0.0);
          sample.solid_angle_sr = std::pow(sample.direction.y, 3) / (f * f);
          signals.push_back(model.sample(sample, beam, frame));
        }
      }
      RandomKey key = frame_key(1, "flash", 0);
      key.b = static_cast<std::uint64_t>(y) * s.detector.width_px + x;
      const DetectorReading r = model.detect(signals, key);
      const std::size_t p = key.b;
      EXPECT_EQ(std::isnan(r.range_m), std::isnan(images.range_m[p]));
      if (!std::isnan(r.range_m)) {
        EXPECT_EQ(r.range_m, images.range_m[p]);
      }
      EXPECT_EQ(r.intensity_w_m2, images.intensity[p]);
    }
  }
}

// The signal model spreads its detector rows over the process's threads: any number of them
// gives the same images, bit for bit (noise included).
TEST(LadarFrameTest, TheSameImagesOnOneTwoAndFourThreads) {
  const Scene s = noisy_edge();
  const SignalModel model(s.sensor, *s.sensor.ladar, lcc::MaterialTable::builtin());
  const auto bits = [](const ladar::LadarImages& images) {
    std::vector<std::vector<float>> all{images.range_m, images.intensity, images.passive, images.valid,
                                        images.returns, images.first_m, images.strongest_m, images.last_m};
    for (const EchoImages* e : {&images.chosen, &images.first, &images.strongest, &images.last}) {
      for (const auto* v : {&e->ideal_range_m, &e->intensity, &e->number, &e->material, &e->incidence_deg}) all.push_back(*v);
    }
    std::vector<std::uint32_t> out;
    for (const std::vector<float>& image : all) {
      for (const float value : image) out.push_back(std::bit_cast<std::uint32_t>(value));
    }
    return out;
  };
  set_parallel_threads(1);
  const std::vector<std::uint32_t> one = bits(simulate(s, model));
  for (const unsigned threads : {2u, 4u}) {
    set_parallel_threads(threads);
    EXPECT_TRUE(bits(simulate(s, model)) == one) << threads << " threads";
  }
  set_parallel_threads(0);
  EXPECT_GT(one.size(), 20u * 48u * 36u);
}

}  // namespace
}  // namespace littoral::ladar
