#pragma once
// Streaming connected-component labelling of the no-data pixels of a raster (4-connected), in
// two passes over the same rows with O(width) row memory plus one entry per provisional label:
// pass 1 builds a union-find of provisional labels with each component's area and whether it
// reaches the edge of the data; pass 2 feeds the same rows again and gets, per pixel, the
// component it belongs to. Labels are assigned in scan order, so pass 2 reproduces pass 1's.
// This is how prep tells small holes (filled) from large ones and from the open sea.

#include <cstdint>
#include <span>
#include <vector>

namespace littoral::prep {

// Per pixel: data, a no-data pixel inside the data's outline, or outside the data altogether.
enum class PixelState : std::uint8_t { kData = 0, kHole = 1, kOutside = 2 };

struct Component {
  std::uint64_t area_px = 0;
  bool reaches_edge = false;   // touches the raster border or a pixel outside the data
};

class NodataComponents {
 public:
  explicit NodataComponents(int width);

  // Pass 1: every row, top to bottom; `last_row` marks the bottom row (the raster border).
  void add_row(std::span<const PixelState> row, bool last_row);
  // Between the passes.
  void finish_first_pass();
  // Pass 2: the same rows again; writes each pixel's component index (or -1 for non-holes).
  void label_row(std::span<const PixelState> row, std::span<std::int64_t> component);

  const std::vector<Component>& components() const { return components_; }

 private:
  std::uint32_t find(std::uint32_t label);
  void unite(std::uint32_t a, std::uint32_t b);
  std::uint32_t new_label();
  // Provisional labels of one row, and the unions and edge contacts they imply.
  void scan(std::span<const PixelState> row, bool first_pass, bool last_row);

  int width_;
  bool first_row_ = true;
  std::vector<PixelState> previous_states_;
  std::vector<std::uint32_t> previous_, current_;   // 0 = not a hole
  std::vector<std::uint32_t> parent_;               // union-find over provisional labels
  std::vector<std::uint64_t> area_;
  std::vector<std::uint8_t> edge_;
  std::uint32_t next_label_ = 1;
  std::vector<std::int64_t> component_of_root_;     // after pass 1
  std::vector<Component> components_;
};

}  // namespace littoral::prep
