#include "ocean/field_texels.hpp"

#include "core/check.hpp"

namespace littoral::ocean {
namespace {

float lerp_half(float a, float b) { return a + 0.5f * (b - a); }

void fill_chain(std::vector<float>& chain, int n, int channels, int levels) {
  for (int l = 0; l + 1 < levels; ++l) {
    next_mip_level(chain.data() + mip_offset(n, channels, l), n >> l, channels,
                   chain.data() + mip_offset(n, channels, l + 1));
  }
}

}  // namespace

int mip_level_count(int n) {
  int levels = 1;
  while ((n >> (levels - 1)) > 1) ++levels;
  return levels;
}

std::size_t mip_offset(int n, int channels, int level) {
  std::size_t offset = 0;
  for (int l = 0; l < level; ++l) {
    const auto side = static_cast<std::size_t>(n >> l);
    offset += side * side * static_cast<std::size_t>(channels);
  }
  return offset;
}

void next_mip_level(const float* level, int side, int channels, float* next) {
  const int half = side / 2;
  const auto at = [&](int i, int j, int c) {
    return level[(static_cast<std::size_t>(j) * side + i) * channels + c];
  };
  for (int j = 0; j < half; ++j) {
    for (int i = 0; i < half; ++i) {
      for (int c = 0; c < channels; ++c) {
        const float below = lerp_half(at(2 * i, 2 * j, c), at(2 * i + 1, 2 * j, c));
        const float above = lerp_half(at(2 * i, 2 * j + 1, c), at(2 * i + 1, 2 * j + 1, c));
        next[(static_cast<std::size_t>(j) * half + i) * channels + c] = lerp_half(below, above);
      }
    }
  }
}

void field_texels(const WaveCascade& cascade, const float* foam, FieldTexels& out) {
  const int n = cascade.spec().n;
  LITTORAL_CHECK((n & (n - 1)) == 0, "a cascade of a power-of-two side");
  out.n = n;
  out.levels = mip_level_count(n);
  out.displacement.resize(mip_offset(n, 4, out.levels));
  out.slopes.resize(mip_offset(n, 2, out.levels));
  const float* dx = cascade.field(Field::kDispX);
  const float* dy = cascade.field(Field::kDispY);
  const float* h = cascade.field(Field::kHeight);
  const float* sx = cascade.field(Field::kSlopeX);
  const float* sy = cascade.field(Field::kSlopeY);
  const std::size_t texels = static_cast<std::size_t>(n) * n;
  for (std::size_t i = 0; i < texels; ++i) {
    float* d = out.displacement.data() + 4 * i;
    d[0] = dx[i], d[1] = dy[i], d[2] = h[i], d[3] = foam != nullptr ? foam[i] : 0.0f;
    out.slopes[2 * i] = sx[i], out.slopes[2 * i + 1] = sy[i];
  }
  fill_chain(out.displacement, n, 4, out.levels);
  fill_chain(out.slopes, n, 2, out.levels);
}

}  // namespace littoral::ocean
