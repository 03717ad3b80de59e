#include "points/ladar_points.hpp"

#include "core/check.hpp"
#include "core/parallel.hpp"
#include "points/classification.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace littoral::points {
namespace {

struct EchoView {
  const std::vector<float>* range;  // measured
  const ladar::EchoImages* echo;
};

// Which of the echo views give a detector its points: those with a return, each return number
// once (first, strongest and last coincide where a detector saw one return). Packed in a byte so
// that the count pass can keep them for the fill: the count in bits 0-1, the k-th view's index in
// bits 2k + 2 and 2k + 3.
struct DetectorReturns {
  std::uint8_t packed = 0;
  std::size_t count() const { return packed & 3u; }
  std::size_t view(std::size_t k) const { return (packed >> (2 * k + 2)) & 3u; }
};

DetectorReturns detector_returns(const std::vector<EchoView>& echoes, std::size_t pixel) {
  std::array<int, 3> seen{};
  std::size_t count = 0;
  unsigned packed = 0;
  for (std::size_t v = 0; v < echoes.size(); ++v) {
    const float number = echoes[v].echo->number[pixel];
    if (!(number >= 1.0f)) continue;  // NaN: no such return
    const int n = static_cast<int>(number);
    if (std::find(seen.begin(), seen.begin() + count, n) != seen.begin() + count) continue;
    seen[count] = n;
    packed |= static_cast<unsigned>(v) << (2 * count + 2);
    ++count;
  }
  return {static_cast<std::uint8_t>(packed | count)};
}

}  // namespace

std::vector<LadarPoint> ladar_points(const ladar::LadarImages& images,
                                     const geo::PinholeIntrinsics& intrinsics,
                                     const geo::SensorPose& pose, const PointTransform& crs,
                                     double gps_time_s, std::span<const std::int16_t> boat_of_material) {
  const int width = intrinsics.width_px, height = intrinsics.height_px;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  LITTORAL_CHECK(images.range_m.size() == pixels && images.returns.size() == pixels && !images.chosen.empty(),
                 "ladar images of the intrinsics' size, with their labels");
  LITTORAL_CHECK(boat_of_material.empty() || boat_of_material.size() == 256, "a boat per material code");
  std::vector<EchoView> echoes;
  if (images.has_returns()) {
    echoes = {{&images.first_m, &images.first}, {&images.strongest_m, &images.strongest}, {&images.last_m, &images.last}};
  } else {
    echoes = {{&images.range_m, &images.chosen}};
  }
  const auto detected = [&](std::size_t pixel) {
    return images.valid[pixel] == 0.0f ? DetectorReturns{} : detector_returns(echoes, pixel);
  };
  // The points of each row start where the rows above end: one count (which keeps each
  // detector's returns), one allocation, every row filled in place on its own core.
  std::vector<DetectorReturns> returns_of(pixels);
  std::vector<std::size_t> row_start(static_cast<std::size_t>(height) + 1, 0);
  parallel_for(static_cast<std::size_t>(height), [&](std::size_t row) {
    std::size_t count = 0;
    for (std::size_t pixel = row * width; pixel < (row + 1) * width; ++pixel) {
      returns_of[pixel] = detected(pixel);
      count += returns_of[pixel].count();
    }
    row_start[row + 1] = count;
  });
  for (std::size_t row = 0; row < static_cast<std::size_t>(height); ++row) row_start[row + 1] += row_start[row];
  std::vector<float> scan_angle_deg(static_cast<std::size_t>(width));
  const double focal = intrinsics.focal_length_px();
  for (int column = 0; column < width; ++column) {
    scan_angle_deg[static_cast<std::size_t>(column)] =
        static_cast<float>(std::atan((column + 0.5 - 0.5 * width) / focal) * 180.0 / std::numbers::pi);
  }
  const geo::PixelRays pixel_ray(intrinsics, pose);
  std::vector<LadarPoint> points(row_start.back());
  std::vector<glm::dvec3> positions(points.size());  // ENU, then the CRS's
  parallel_for(static_cast<std::size_t>(height), [&](std::size_t r) {
    std::size_t next = row_start[r];
    for (int column = 0; column < width; ++column) {
      const std::size_t pixel = r * width + static_cast<std::size_t>(column);
      const DetectorReturns returns = returns_of[pixel];
      if (returns.count() == 0) continue;
      const glm::dvec3 ray = pixel_ray({column + 0.5, static_cast<double>(r) + 0.5});
      for (std::size_t k = 0; k < returns.count(); ++k) {
        const EchoView& view = echoes[returns.view(k)];
        const ladar::EchoImages& e = *view.echo;
        LadarPoint& p = points[next];
        p.range_m = (*view.range)[pixel];
        positions[next++] = pose.position_enu + static_cast<double>(p.range_m) * ray;
        p.gps_time_s = gps_time_s;
        p.ideal_range_m = e.ideal_range_m[pixel];
        p.intensity_w_m2 = e.intensity[pixel];
        p.incidence_deg = e.incidence_deg[pixel];
        p.scan_angle_deg = scan_angle_deg[static_cast<std::size_t>(column)];
        p.row = static_cast<std::uint16_t>(r);
        p.column = static_cast<std::uint16_t>(column);
        p.return_number = static_cast<std::uint8_t>(std::min(static_cast<int>(e.number[pixel]), 15));
        p.number_of_returns = static_cast<std::uint8_t>(std::clamp(static_cast<int>(images.returns[pixel]), 1, 15));
        p.classification = asprs_class(e.material[pixel]);
        const float material = e.material[pixel];
        if (material >= 0.0f && material <= 254.0f) {
          p.material = static_cast<std::uint8_t>(material + 0.5f);  // the nearest code
          if (!boat_of_material.empty()) p.boat = boat_of_material[p.material];
        }
      }
    }
  });
  crs.transform(positions);
  constexpr std::size_t kChunk = 4096;
  parallel_for((points.size() + kChunk - 1) / kChunk, [&](std::size_t c) {
    for (std::size_t i = c * kChunk; i < std::min(points.size(), (c + 1) * kChunk); ++i) points[i].position = positions[i];
  });
  return points;
}
}  // namespace littoral::points
