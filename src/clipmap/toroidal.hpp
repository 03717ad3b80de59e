#pragma once
// Toroidal (wraparound) addressing of a clipmap level's textures (Losasso & Hoppe 2004, sec. 4.2;
// Asirvatham & Hoppe 2005): a level's n x n samples live in an n x n texture at
// (x mod n, y mod n), so when the level moves only the newly exposed L-shaped strips of samples
// are fetched and uploaded; a move of n or more samples on an axis replaces the level whole.
// Plain C++: the plan of what to upload, in sample and in texel coordinates.

#include "clipmap/layout.hpp"

#include <vector>

namespace littoral::clipmap {

// A rectangle of samples in level coordinates ([x, x + width) x [y, y + height)).
struct SampleRect {
  std::int64_t x = 0;
  std::int64_t y = 0;
  int width = 0;
  int height = 0;
  std::int64_t area() const { return std::int64_t{width} * height; }
};

// A rectangle of texels of the wrapped texture, and where its samples start in level coordinates.
struct TexelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  std::int64_t sample_x = 0;
  std::int64_t sample_y = 0;
};

inline int wrap(std::int64_t coordinate, int n) {
  const auto r = static_cast<int>(coordinate % n);
  return r < 0 ? r + n : r;
}

// The samples a window of n x n samples at `to` has that one at `from` did not: at most two
// disjoint rectangles (a column strip of full height and a row strip without its corner), or
// the whole window when it moved n or more on either axis. Empty when to == from.
std::vector<SampleRect> exposed_samples(Int2 from, Int2 to, int n);

// Splits a sample rectangle (inside a window of n) into the texel rectangles of the wrapped
// texture it maps to: up to four, where it crosses the texture's edges.
std::vector<TexelRect> wrapped_texels(const SampleRect& samples, int n);

// Test model and CPU mirror of one wrapped level: an n x n buffer addressed toroidally.
template <class T>
class ToroidalBuffer {
 public:
  explicit ToroidalBuffer(int n) : n_(n), texels_(static_cast<std::size_t>(n) * n) {}
  int n() const { return n_; }
  T& at(std::int64_t x, std::int64_t y) {
    return texels_[static_cast<std::size_t>(wrap(y, n_)) * n_ + wrap(x, n_)];
  }
  const T& at(std::int64_t x, std::int64_t y) const {
    return texels_[static_cast<std::size_t>(wrap(y, n_)) * n_ + wrap(x, n_)];
  }

 private:
  int n_;
  std::vector<T> texels_;
};

}  // namespace littoral::clipmap
