#version 450 core
// Clipmap terrain (Asirvatham & Hoppe 2005): one draw per region of a level, no vertex buffers;
// gl_VertexID picks the vertex of the region's grid. Each level's n x n vertex data lives in a
// layer of `levels`, addressed toroidally: texel (X mod n, Y mod n) of vertex (X, Y). A texel
// holds the exact ENU position minus the map-frame grid position (dx, dy, dz) and the height h
// (NaN = no data), so positions are rebuilt camera-relative from small numbers only. Near the
// level's outer edge the vertex blends towards the coarser level's surface (transition width
// blend_width cells) so that levels meet without cracks or pops. Normals are not computed here:
// the fragment shader reads the level's normal map (twice the geometry's resolution, from finer
// data: clipmap/normal_map.hpp) at v_level_cells and blends it towards the coarser level's by
// v_blend, the same weight the geometry takes.

layout(binding = 0) uniform sampler2DArray levels;
#ifdef WITH_CLASSES
// Material class of each vertex (nearest package cell; 255 = none), for the land-cover passes.
layout(binding = 1) uniform usampler2DArray classes;
flat out uint v_class;
#endif
out vec2 v_level_cells;  // the vertex in its level's cells from the level origin
out float v_blend;       // the weight of the coarser level's surface here

#include "clipmap_level.glsl"

out vec3 v_position_rel_m;
out float v_height_m;
out float v_valid;

vec4 fetch(ivec2 mod_2n, int layer) {
  return texelFetch(levels, ivec3(mod_2n % n, layer), 0);
}

// The coarser level's surface under this vertex: its node, or the mean of the two or four
// coarse nodes around it; as a delta to add to the same grid position.
vec4 coarse_delta(ivec2 mod_2n) {
  ivec2 lo = mod_2n >> 1, hi = (mod_2n + 1) >> 1;
  vec4 sum = vec4(0.0);
  float count = 0.0;
  ivec2 corners[4] = ivec2[4](ivec2(lo.x, lo.y), ivec2(hi.x, lo.y), ivec2(lo.x, hi.y), ivec2(hi.x, hi.y));
  for (int i = 0; i < 4; ++i) {
    vec4 t = texelFetch(levels, ivec3(corners[i] % n, level + 1), 0);
    if (!isnan(t.w)) {
      sum += t;
      count += 1.0;
    }
  }
  return count > 0.0 ? sum / count : vec4(0.0, 0.0, 0.0, uintBitsToFloat(0x7fc00000u));
}

void main() {
  ivec2 local = vertex_local();
  vec4 fine = fetch(origin_mod_2n + local, level);
  vec3 delta = fine.xyz;
  float height = fine.w;
  v_blend = 0.0;
  float alpha = coarse_weight(local);
  if (alpha > 0.0) {
    vec4 coarse = coarse_delta(origin_mod_2n + local);
    if (!isnan(coarse.w) && !isnan(height)) {
      delta = mix(delta, coarse.xyz, alpha);
      height = mix(height, coarse.w, alpha);
      v_blend = alpha;
    }
  }
  v_height_m = height;
  v_valid = isnan(height) ? 0.0 : 1.0;
#ifdef WITH_CLASSES
  v_class = texelFetch(classes, ivec3((origin_mod_2n + local) % n, level), 0).r;
#endif
  v_level_cells = vec2(local);
  vec3 rel = vec3(origin_rel_m + vec2(local) * cell_m + delta.xy, delta.z - camera_up_m);
  if (isnan(height)) rel = vec3(0.0, 0.0, -1.0e7);
  v_position_rel_m = rel;
  gl_Position = view_projection * vec4(rel, 1.0);
}
