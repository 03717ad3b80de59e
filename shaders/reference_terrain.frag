#version 450 core
// Range: the length of the interpolated camera-relative position, i.e. the exact distance to
// the point of the triangle seen through the pixel centre. Visual (when WITH_VISUAL is
// defined): Lambertian albedo by height and slope, lit by the sun and a uniform sky, fading to
// the horizon colour with distance (Koschmieder haze). With WITH_CLASSES (a clipmap over a
// package with land cover) the albedo is the material table's for the triangle's class (its
// provoking vertex's: hard class edges) or, with SPLAT, the splat of the classes around the
// fragment (below). Surface (the ladar and IR passes' G-buffer): the unit normal in ENU and the
// class code (255: none); blend: the second class, its weight and both classes' region
// variations (lcc/surface_blend.hpp).

in vec3 v_position_rel_m;
in float v_height_m;
#ifdef CLIPMAP
// The clipmap's normal comes from its level's normal map (clipmap/normal_map.hpp): 2n x 2n
// texels a level, texel t at lattice point t / 2, octahedrally encoded, filtered bilinearly
// (the map is toroidal, so repeat wrapping is its own), blended towards the coarser level's map
// by the geometry's transition weight.
in float v_valid;       // 0 where a corner of the triangle has no data
in vec2 v_level_cells;  // the fragment in its level's cells from the level origin
in float v_blend;
layout(binding = 4) uniform sampler2DArray normal_map;
uniform int level;
uniform int n;
uniform ivec2 origin_mod_2n;
uniform bool coarsest;

vec3 decode_normal(vec2 e) {
  vec3 v = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (v.z < 0.0) v.xy = (1.0 - abs(v.yx)) * vec2(e.x < 0.0 ? -1.0 : 1.0, e.y < 0.0 ? -1.0 : 1.0);
  return normalize(v);
}

vec3 clipmap_normal() {
  vec2 at = vec2(origin_mod_2n) + v_level_cells;  // this level's vertex units, modulo 2n
  float size = float(2 * n);
  vec3 normal = decode_normal(textureLod(normal_map, vec3((2.0 * at + 0.5) / size, float(level)), 0.0).rg);
  if (!coarsest && v_blend > 0.0) {
    // The same point in the coarser level: half the coordinates, so texel at.
    vec3 coarse = decode_normal(textureLod(normal_map, vec3((at + 0.5) / size, float(level + 1)), 0.0).rg);
    normal = normalize(mix(normal, coarse, v_blend));
  }
  return normal;
}
#else
in vec3 v_normal_enu;
in float v_slope_deg;
#endif
#ifdef WITH_CLASSES
flat in uint v_class;
uniform vec3 class_albedo[32];  // negative: no class
#endif
#ifdef SPLAT
// Splatting. The class layer holds each vertex's class; the fragment's place
// in its level (v_level_cells) is displaced by periodic noise of splat_amplitude cells, so that
// boundaries do not follow the raster, and the classes of the four vertices around it are
// weighted bilinearly, sharpened (w^4, renormalised: the transition is about a third of a cell
// wide). Each class's tileable region (render/land_cover_splat.hpp) is sampled in world space
// with explicit gradients, so a distant surface filters to the class mean without shimmer, and
// the noise itself fades to no displacement with distance.
layout(binding = 1) uniform usampler2DArray classes;
layout(binding = 2) uniform sampler2DArray regions;  // layer = class code
layout(binding = 3) uniform sampler2D splat_noise;   // two fields in [0, 1], 64 cells a period
uniform ivec2 origin_mod_noise;  // the level origin modulo the noise period
uniform vec2 region_origin_m;    // the camera's ENU east/north modulo tile_m
uniform float tile_m;
uniform float splat_amplitude;   // cells

struct Splat {
  uint codes[4];
  float weights[4];  // sorted, largest first; sum 1
  int count;
};

vec2 noise_uv() { return (vec2(origin_mod_noise) + v_level_cells) / 64.0; }

Splat splat_classes(vec2 noise_dx, vec2 noise_dy) {
  vec2 noise = textureGrad(splat_noise, noise_uv(), noise_dx, noise_dy).rg * 2.0 - 1.0;
  vec2 p = clamp(v_level_cells + splat_amplitude * noise, vec2(0.0), vec2(float(n - 1)));
  ivec2 i0 = min(ivec2(floor(p)), ivec2(n - 2));
  vec2 f = p - vec2(i0);
  vec4 w = vec4((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y);
  w = w * w;
  w = w * w;
  w /= (w.x + w.y + w.z + w.w);
  const ivec2 corner[4] = ivec2[4](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 1));
  Splat s;
  s.count = 0;
  for (int k = 0; k < 4; ++k) {
    uint code = texelFetch(classes, ivec3((origin_mod_2n + i0 + corner[k]) % n, level), 0).r;
    int j = 0;
    while (j < s.count && s.codes[j] != code) ++j;
    if (j == s.count) {
      s.codes[j] = code;
      s.weights[j] = 0.0;
      ++s.count;
    }
    s.weights[j] += w[k];
  }
  for (int a = 1; a < s.count; ++a) {  // insertion sort, largest weight first
    for (int b = a; b > 0 && s.weights[b] > s.weights[b - 1]; --b) {
      float tw = s.weights[b]; s.weights[b] = s.weights[b - 1]; s.weights[b - 1] = tw;
      uint tc = s.codes[b]; s.codes[b] = s.codes[b - 1]; s.codes[b - 1] = tc;
    }
  }
  return s;
}

// Without the visual pass the regions are R16F: the variation alone, in .r.
#ifdef WITH_VISUAL
#define VARIATION(region) (region).a
#else
#define VARIATION(region) (region).r
#endif
#endif

uniform float max_range_m;
uniform vec3 sun_direction_enu;  // unit vector towards the sun
uniform vec3 horizon_radiance;   // sky colour at the horizon, linear
uniform float visibility_m;      // meteorological range of the haze

layout(location = 0) out vec4 out_visual;
layout(location = 1) out float out_range_m;
layout(location = 2) out vec4 out_surface;
layout(location = 3) out vec4 out_blend;

#ifdef WITH_VISUAL
vec3 albedo(float height, float slope) {
  const vec3 lowland = vec3(0.07, 0.10, 0.035);  // cultivated land and scrub
  const vec3 upland = vec3(0.15, 0.13, 0.07);    // heath, sparse grass
  const vec3 alpine = vec3(0.22, 0.21, 0.19);    // scree and bare rock
  const vec3 snow = vec3(0.80, 0.82, 0.86);
  const vec3 cliff = vec3(0.25, 0.23, 0.21);
  vec3 colour = mix(lowland, upland, smoothstep(600.0, 1500.0, height));
  colour = mix(colour, alpine, smoothstep(1900.0, 2500.0, height));
  colour = mix(colour, snow, smoothstep(2900.0, 3100.0, height) * (1.0 - smoothstep(30.0, 45.0, slope)));
  return mix(colour, cliff, smoothstep(35.0, 55.0, slope));
}
#endif

void main() {
#ifdef SPLAT
  vec2 uv = (region_origin_m + v_position_rel_m.xy) / tile_m;  // before any discard
  vec2 uv_dx = dFdx(uv), uv_dy = dFdy(uv);
  vec2 noise_dx = dFdx(noise_uv()), noise_dy = dFdy(noise_uv());
#endif
#ifdef CLIPMAP
  if (v_valid < 0.999) discard;
#endif
  float range_m = length(v_position_rel_m);
  if (range_m > max_range_m) discard;
  out_range_m = range_m;
#ifdef CLIPMAP
  vec3 normal = clipmap_normal();
  float slope_deg = degrees(acos(clamp(normal.z, -1.0, 1.0)));
#else
  vec3 normal = normalize(v_normal_enu);
  float slope_deg = v_slope_deg;
#endif
  out_blend = vec4(255.0, 0.0, 0.0, 0.0);
#if defined(SPLAT)
  Splat s = splat_classes(noise_dx, noise_dy);
  vec4 region[4];
  for (int j = 0; j < s.count; ++j) {
    region[j] = s.codes[j] < 32u ? textureGrad(regions, vec3(uv, float(s.codes[j])), uv_dx, uv_dy)
                                 : vec4(1.0, 1.0, 1.0, 0.0);
  }
  out_surface = vec4(normal, float(min(s.codes[0], 255u)));
  if (s.count > 1) {
    out_blend = vec4(float(min(s.codes[1], 255u)), s.weights[1] / (s.weights[0] + s.weights[1]),
                     VARIATION(region[0]), VARIATION(region[1]));
  } else {
    out_blend.z = VARIATION(region[0]);
  }
#elif defined(WITH_CLASSES)
  out_surface = vec4(normal, float(min(v_class, 255u)));
#else
  out_surface = vec4(normal, 255.0);
#endif
#ifdef WITH_VISUAL
  float direct = max(dot(normal, sun_direction_enu), 0.0) * step(0.0, sun_direction_enu.z);
  float sky = 0.25 * (0.5 + 0.5 * normal.z);
  vec3 base = albedo(v_height_m, slope_deg);
#if defined(SPLAT)
  vec3 mixed = vec3(0.0);
  for (int j = 0; j < s.count; ++j) {
    bool known = s.codes[j] < 32u && class_albedo[s.codes[j]].x >= 0.0;
    mixed += s.weights[j] * (known ? class_albedo[s.codes[j]] * region[j].rgb : base);
  }
  base = mixed;
#elif defined(WITH_CLASSES)
  if (v_class < 32u && class_albedo[v_class].x >= 0.0) base = class_albedo[v_class];
#endif
  vec3 surface = base * (direct + sky);
  float transmittance = exp(-3.912 * range_m / visibility_m);
  out_visual = vec4(mix(horizon_radiance, surface, transmittance), 1.0);
#else
  out_visual = vec4(0.0);
#endif
}
