#include "data-prep/components.hpp"

#include "core/check.hpp"

#include <numeric>

namespace littoral::prep {

NodataComponents::NodataComponents(int width)
    : width_(width),
      previous_states_(static_cast<std::size_t>(width), PixelState::kOutside),
      previous_(static_cast<std::size_t>(width), 0),
      current_(static_cast<std::size_t>(width), 0),
      parent_{0}, area_{0}, edge_{0} {
  LITTORAL_CHECK(width > 0, "a raster has at least one column");
}

std::uint32_t NodataComponents::find(std::uint32_t label) {
  while (parent_[label] != label) {
    parent_[label] = parent_[parent_[label]];
    label = parent_[label];
  }
  return label;
}

void NodataComponents::unite(std::uint32_t a, std::uint32_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return;
  if (b < a) std::swap(a, b);
  parent_[b] = a;
  area_[a] += area_[b];
  edge_[a] = static_cast<std::uint8_t>(edge_[a] | edge_[b]);
}

std::uint32_t NodataComponents::new_label() {
  const std::uint32_t label = next_label_++;
  if (label >= parent_.size()) {
    parent_.push_back(label);
    area_.push_back(0);
    edge_.push_back(0);
  }
  return label;
}

void NodataComponents::scan(std::span<const PixelState> row, bool first_pass, bool last_row) {
  LITTORAL_CHECK(row.size() == static_cast<std::size_t>(width_), "rows have the raster's width");
  for (int i = 0; i < width_; ++i) {
    const auto index = static_cast<std::size_t>(i);
    current_[index] = 0;
    const PixelState up_state = first_row_ ? PixelState::kOutside : previous_states_[index];
    if (row[index] != PixelState::kHole) {
      // An outside pixel below a hole is an edge contact of that hole.
      if (first_pass && row[index] == PixelState::kOutside && up_state == PixelState::kHole) {
        edge_[find(previous_[index])] = 1;
      }
      continue;
    }
    const std::uint32_t left = i > 0 ? current_[index - 1] : 0;
    const std::uint32_t up = up_state == PixelState::kHole ? previous_[index] : 0;
    std::uint32_t label = left ? left : up;
    if (!label) label = new_label();
    current_[index] = label;
    if (!first_pass) continue;
    if (left && up) unite(left, up);
    const std::uint32_t root = find(label);
    area_[root] += 1;
    const bool border = first_row_ || last_row || i == 0 || i == width_ - 1;
    const bool touches_outside = up_state == PixelState::kOutside ||
                                 (i > 0 && row[index - 1] == PixelState::kOutside) ||
                                 (i + 1 < width_ && row[index + 1] == PixelState::kOutside);
    if (border || touches_outside) edge_[root] = 1;
  }
  std::copy(row.begin(), row.end(), previous_states_.begin());
  std::swap(previous_, current_);
  first_row_ = false;
}

void NodataComponents::add_row(std::span<const PixelState> row, bool last_row) {
  LITTORAL_CHECK(component_of_root_.empty(), "add_row() comes before finish_first_pass()");
  scan(row, true, last_row);
}

void NodataComponents::finish_first_pass() {
  component_of_root_.assign(parent_.size(), -1);
  for (std::uint32_t label = 1; label < next_label_; ++label) {
    const std::uint32_t root = find(label);
    if (component_of_root_[root] < 0) {
      component_of_root_[root] = static_cast<std::int64_t>(components_.size());
      components_.push_back({area_[root], edge_[root] != 0});
    }
  }
  // Pass 2 replays the labelling from the top.
  next_label_ = 1;
  first_row_ = true;
  std::fill(previous_.begin(), previous_.end(), 0);
}

void NodataComponents::label_row(std::span<const PixelState> row,
                                 std::span<std::int64_t> component) {
  LITTORAL_CHECK(!component_of_root_.empty() || components_.empty(),
                 "label_row() comes after finish_first_pass()");
  scan(row, false, false);
  for (std::size_t i = 0; i < row.size(); ++i) {
    component[i] = previous_[i] ? component_of_root_[find(previous_[i])] : -1;
  }
}

}  // namespace littoral::prep
