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
  const double focal = intrinsics.focal_length_px();
  std::vector<std::vector<LadarPoint>> rows(static_cast<std::size_t>(height));
  parallel_for(rows.size(), [&](std::size_t r) {
    std::vector<LadarPoint>& points = rows[r];
    const int row = static_cast<int>(r);
    for (int column = 0; column < width; ++column) {
      const std::size_t pixel = static_cast<std::size_t>(row) * width + column;
      if (images.valid[pixel] == 0.0f) continue;
      const glm::dvec2 uv(column + 0.5, row + 0.5);
      const glm::dvec3 ray = geo::pixel_ray(intrinsics, pose, uv);
      std::array<int, 3> seen{};  // the numbers of the returns written for this detector
      std::size_t seen_count = 0;
      for (const EchoView& view : echoes) {
        const ladar::EchoImages& e = *view.echo;
        if (!(e.number[pixel] >= 1.0f)) continue;  // NaN: no such return
        const int number = static_cast<int>(e.number[pixel]);
        if (std::find(seen.begin(), seen.begin() + seen_count, number) != seen.begin() + seen_count) {
          continue;
        }
        seen[seen_count++] = number;
        LadarPoint p;
        p.range_m = (*view.range)[pixel];
        p.position = pose.position_enu + static_cast<double>(p.range_m) * ray;  // ENU until below
        p.gps_time_s = gps_time_s;
        p.ideal_range_m = e.ideal_range_m[pixel];
        p.intensity_w_m2 = e.intensity[pixel];
        p.incidence_deg = e.incidence_deg[pixel];
        p.scan_angle_deg = static_cast<float>(std::atan((uv.x - 0.5 * width) / focal) * 180.0 / std::numbers::pi);
        p.row = static_cast<std::uint16_t>(row);
        p.column = static_cast<std::uint16_t>(column);
        p.return_number = static_cast<std::uint8_t>(std::min(number, 15));
        p.number_of_returns = static_cast<std::uint8_t>(std::clamp(static_cast<int>(images.returns[pixel]), 1, 15));
        p.classification = asprs_class(e.material[pixel]);
        const float material = e.material[pixel];
        if (material >= 0.0f && material <= 254.0f) {
          p.material = static_cast<std::uint8_t>(std::lround(material));
          if (!boat_of_material.empty()) p.boat = boat_of_material[p.material];
        }
        points.push_back(p);
      }
    }
  });
  std::vector<LadarPoint> points;
  for (const std::vector<LadarPoint>& row : rows) points.insert(points.end(), row.begin(), row.end());
  std::vector<glm::dvec3> positions(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) positions[i] = points[i].position;
  crs.transform(positions);
  for (std::size_t i = 0; i < points.size(); ++i) points[i].position = positions[i];
  return points;
}
}  // namespace littoral::points
