// The FFT ocean's fields on the GPU, shared by clipmap_water.vert and water.frag: the depth
// bands a depth blends (OceanSurface::band_weights, ocean/ocean_surface.hpp) and the waves'
// displacement and height summed over the cascades of those bands, each cascade's fields read
// at the mip level whose texels are half a vertex spacing of `cells` of this level's cells
// (docs/design.md, "Ocean").

const int kMaxCascades = 4;
const int kMaxBands = 7;
layout(binding = 2) uniform sampler2DArray displacement;  // dispX, dispY, height, foam
uniform int cascades;
uniform int bands;
uniform float band_depth_m[kMaxBands];        // band 0: deep water (any large value)
uniform float texels_per_cell[kMaxCascades];  // cell_m / (patch side / N)

// The two bands and their weights for a depth (OceanSurface::band_weights).
void band_weights(float depth, out ivec2 band, out vec2 weight) {
  band = ivec2(0);
  weight = vec2(0.0);
  if (!(depth > 0.0)) return;
  int last = bands - 1;
  if (last == 0 || depth >= 2.0 * band_depth_m[1]) {
    weight = vec2(1.0, 0.0);
    return;
  }
  if (depth <= band_depth_m[last]) {
    band = ivec2(last);
    weight = vec2(depth / band_depth_m[last], 0.0);
    return;
  }
  for (int b = 0; b < last; ++b) {
    float upper = b == 0 ? 2.0 * band_depth_m[1] : band_depth_m[b];
    float lower = band_depth_m[b + 1];
    if (depth > lower) {
      float f = log(depth / lower) / log(upper / lower);
      band = ivec2(b, b + 1);
      weight = vec2(f, 1.0 - f);
      return;
    }
  }
}

// Displacement (x, y) and height of the sea at patch coordinates `uv` (one per cascade).
vec3 sea_offset(vec2 uv[kMaxCascades], ivec2 band, vec2 weight, float cells) {
  vec3 offset = vec3(0.0);
  for (int c = 0; c < cascades; ++c) {
    float lod = max(0.0, log2(cells * texels_per_cell[c]) - 1.0);
    for (int k = 0; k < 2; ++k) {
      if (weight[k] == 0.0) continue;
      offset += weight[k] * textureLod(displacement, vec3(uv[c], float(band[k] * cascades + c)), lod).xyz;
    }
  }
  return offset;
}
