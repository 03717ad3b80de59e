#include "render/view.hpp"

#include <GeographicLib/Math.hpp>

namespace littoral::render {

glm::dvec3 sun_direction_enu(double azimuth_deg, double elevation_deg) {
  using GeographicLib::Math;
  return {Math::sind(azimuth_deg) * Math::cosd(elevation_deg),
          Math::cosd(azimuth_deg) * Math::cosd(elevation_deg), Math::sind(elevation_deg)};
}

}  // namespace littoral::render
