#version 450 core
// The water pass on the clipmap: the same attribute-less region draws as
// clipmap_terrain.vert, over the water levels of the level store (level_store.hpp, water layer),
// each texel the still-water point's delta from its lattice position and the depth there (NaN:
// not sea). Each vertex moves by the FFT ocean's choppy displacement and height
// (ocean/cascade.hpp), summed over the cascades and blended between the two depth bands around
// the local depth exactly as OceanSurface::band_weights() does on the CPU, so the physics query
// and the drawn surface are the same surface. The fields are read at the mip level whose texels
// are half the vertex spacing (the vertex grid's Nyquist limit: a whole spacing flattened a
// high sensor's sea, docs/design.md "Ocean"); patch coordinates come from a per-level origin
// formed in double on the CPU, so nothing jitters far from the scene origin. A vertex that is not
// sea but has a sea neighbour is kept, dry (a still shoreline, hidden under the land), so land
// and water meet without a gap. Depths are signed: negative where the terrain stands above the
// sea level (level_store.hpp), no waves there. The boats' wakes (render/water_pass.hpp) add their height
// at the vertex's lattice point, evaluated on the CPU, on the levels wake_level_mask names, and
// their foam's coverage there.

layout(binding = 0) uniform sampler2DArray water_levels;
layout(binding = 4) uniform sampler2DArray wake_levels;   // height, d/dx, d/dy, foam by vertex
uniform uint wake_level_mask;

#include "clipmap_level.glsl"
#include "sea_waves.glsl"

uniform vec2 origin_uv[kMaxCascades];   // this level's origin vertex in patch units, wrapped
uniform float cell_uv[kMaxCascades];    // cell_m / patch side

out vec3 v_position_rel_m;
out vec2 v_uv[kMaxCascades];
out float v_depth_m;
out float v_valid;
out vec2 v_wake_slope;
out float v_wake_foam;
out vec3 v_sea_offset;  // the waves' displacement and height here, for water.frag's range step
out float v_lod_cells;  // the vertex spacing the fields are read at, in this level's cells

vec4 water_at(ivec2 local) {
  return texelFetch(water_levels, ivec3((origin_mod_2n + clamp(local, ivec2(0), ivec2(n - 1))) % n, level), 0);
}

void main() {
  ivec2 local = vertex_local();
  vec4 water = water_at(local);
  bool sea = !isnan(water.w);
  bool shore = !sea && (!isnan(water_at(local + ivec2(1, 0)).w) || !isnan(water_at(local - ivec2(1, 0)).w) ||
                        !isnan(water_at(local + ivec2(0, 1)).w) || !isnan(water_at(local - ivec2(0, 1)).w));
  float depth = sea ? water.w : -1.0e3;  // dry: no waves, no shore foam
  // Towards the coarser level near this level's edge: the mip level of its spacing, and its
  // still-water position (the mean of the coarse nodes around, as the terrain does).
  float alpha = coarse_weight(local);
  vec3 still = water.xyz;
  if (alpha > 0.0) {
    ivec2 m = origin_mod_2n + local, lo = m >> 1, hi = (m + 1) >> 1;
    vec3 coarse = 0.25 * (texelFetch(water_levels, ivec3(ivec2(lo.x, lo.y) % n, level + 1), 0).xyz +
                          texelFetch(water_levels, ivec3(ivec2(hi.x, lo.y) % n, level + 1), 0).xyz +
                          texelFetch(water_levels, ivec3(ivec2(lo.x, hi.y) % n, level + 1), 0).xyz +
                          texelFetch(water_levels, ivec3(ivec2(hi.x, hi.y) % n, level + 1), 0).xyz);
    still = mix(still, coarse, alpha);
  }
  vec2 uv[kMaxCascades];
  for (int c = 0; c < kMaxCascades; ++c) {
    uv[c] = c < cascades ? origin_uv[c] + vec2(local) * cell_uv[c] : vec2(0.0);
    v_uv[c] = uv[c];
  }
  ivec2 band;
  vec2 weight;
  band_weights(depth, band, weight);
  vec3 offset = sea || shore ? sea_offset(uv, band, weight, 1.0 + alpha) : vec3(0.0);
  v_sea_offset = offset;
  v_lod_cells = 1.0 + alpha;
  v_wake_slope = vec2(0.0);
  v_wake_foam = 0.0;
  if (sea && ((wake_level_mask >> uint(level)) & 1u) != 0u) {
    vec4 wake = texelFetch(wake_levels, ivec3(local, level), 0);
    offset.z += wake.x;
    v_wake_slope = wake.yz;
    v_wake_foam = wake.w;
  }
  v_depth_m = depth;
  v_valid = sea || shore ? 1.0 : 0.0;
  vec3 rel = vec3(origin_rel_m + vec2(local) * cell_m + still.xy + offset.xy,
                  still.z + offset.z - camera_up_m);
  // A vertex that is neither stays where it is (not far away, which would smear the triangles
  // that share it across the image); the fragments of its triangles are discarded.
  v_position_rel_m = rel;
  gl_Position = view_projection * vec4(rel, 1.0);
}
