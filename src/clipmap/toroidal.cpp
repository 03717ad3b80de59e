#include "clipmap/toroidal.hpp"

#include "core/check.hpp"

#include <algorithm>
#include <cstdlib>

namespace littoral::clipmap {

std::vector<SampleRect> exposed_samples(Int2 from, Int2 to, int n) {
  const std::int64_t dx = to.x - from.x, dy = to.y - from.y;
  if (dx == 0 && dy == 0) return {};
  if (std::llabs(dx) >= n || std::llabs(dy) >= n) return {{to.x, to.y, n, n}};
  std::vector<SampleRect> rects;
  // Columns that entered on the east (dx > 0) or west (dx < 0), over the new window's height.
  const int columns = static_cast<int>(std::llabs(dx));
  if (columns > 0) {
    const std::int64_t x = dx > 0 ? from.x + n : to.x;
    rects.push_back({x, to.y, columns, n});
  }
  // Rows that entered on the north or south, without the columns already taken.
  const int rows = static_cast<int>(std::llabs(dy));
  if (rows > 0) {
    const std::int64_t y = dy > 0 ? from.y + n : to.y;
    const std::int64_t x = dx > 0 ? to.x : to.x + columns;
    rects.push_back({x, y, n - columns, rows});
  }
  rects.erase(std::remove_if(rects.begin(), rects.end(),
                             [](const SampleRect& r) { return r.width <= 0 || r.height <= 0; }),
              rects.end());
  return rects;
}

std::vector<TexelRect> wrapped_texels(const SampleRect& samples, int n) {
  LITTORAL_CHECK(samples.width <= n && samples.height <= n, "a window holds at most n x n");
  std::vector<TexelRect> texels;
  const int x0 = wrap(samples.x, n), y0 = wrap(samples.y, n);
  const int first_width = std::min(samples.width, n - x0);
  const int first_height = std::min(samples.height, n - y0);
  const int widths[2] = {first_width, samples.width - first_width};
  const int heights[2] = {first_height, samples.height - first_height};
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      if (widths[i] <= 0 || heights[j] <= 0) continue;
      texels.push_back({i == 0 ? x0 : 0, j == 0 ? y0 : 0, widths[i], heights[j],
                        samples.x + (i == 0 ? 0 : first_width),
                        samples.y + (j == 0 ? 0 : first_height)});
    }
  }
  return texels;
}

}  // namespace littoral::clipmap
