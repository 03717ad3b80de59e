#pragma once
// Dropping finer levels when the viewer is high (Losasso & Hoppe 2004 sec. 4.1):
//  kNone    every level is drawn;
//  kPixel   a level whose cells are under half a pixel at h (cell < h x pixel angle / 2) is
//           dropped: sub-pixel detail only, so the image loses nothing a sensor resolves;
//  kExtent  Losasso & Hoppe's rule, a level whose extent (n - 1) cell is under 2.5 h is dropped
//           (independent of the sensor's resolution: at nadir 3 km above the demo DTM it drops
//           the 25 m level that a 640-pixel, 40 degree sensor resolves with 7 pixels a cell).

#include <array>
#include <string_view>

namespace littoral::clipmap {

enum class LevelDrop { kNone, kPixel, kExtent };

// The names in scene files and plans, in enumerator order.
inline constexpr std::array<std::string_view, 3> kLevelDropNames{"none", "pixel", "extent"};
inline const char* to_string(LevelDrop drop) { return kLevelDropNames[static_cast<std::size_t>(drop)].data(); }

}  // namespace littoral::clipmap
