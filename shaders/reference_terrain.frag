#version 450 core
// Range: the length of the interpolated camera-relative position, i.e. the exact distance to
// the point of the triangle seen through the pixel centre. Visual (when WITH_VISUAL is
// defined): Lambertian albedo by height and slope, lit by the sun and a uniform sky, fading to
// the horizon colour with distance (Koschmieder haze). With WITH_CLASSES (a clipmap over a
// package with land cover) the albedo is the material table's for the triangle's class (its
// provoking vertex's: hard class edges until the land-cover splatting replaces them).
// Surface (the ladar pass's G-buffer): the unit normal in ENU and the class code (255: none).

in vec3 v_position_rel_m;
in vec3 v_normal_enu;
in float v_height_m;
in float v_slope_deg;
#ifdef CLIPMAP
in float v_valid;  // 0 where a corner of the triangle has no data
#endif
#ifdef WITH_CLASSES
flat in uint v_class;
uniform vec3 class_albedo[32];  // negative: no class
#endif

uniform float max_range_m;
uniform vec3 sun_direction_enu;  // unit vector towards the sun
uniform vec3 horizon_radiance;   // sky colour at the horizon, linear
uniform float visibility_m;      // meteorological range of the haze

layout(location = 0) out vec4 out_visual;
layout(location = 1) out float out_range_m;
layout(location = 2) out vec4 out_surface;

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
#ifdef CLIPMAP
  if (v_valid < 0.999) discard;
#endif
  float range_m = length(v_position_rel_m);
  if (range_m > max_range_m) discard;
  out_range_m = range_m;
  vec3 normal = normalize(v_normal_enu);
#ifdef WITH_CLASSES
  out_surface = vec4(normal, float(min(v_class, 255u)));
#else
  out_surface = vec4(normal, 255.0);
#endif
#ifdef WITH_VISUAL
  float direct = max(dot(normal, sun_direction_enu), 0.0) * step(0.0, sun_direction_enu.z);
  float sky = 0.25 * (0.5 + 0.5 * normal.z);
  vec3 base = albedo(v_height_m, v_slope_deg);
#ifdef WITH_CLASSES
  if (v_class < 32u && class_albedo[v_class].x >= 0.0) base = class_albedo[v_class];
#endif
  vec3 surface = base * (direct + sky);
  float transmittance = exp(-3.912 * range_m / visibility_m);
  out_visual = vec4(mix(horizon_radiance, surface, transmittance), 1.0);
#else
  out_visual = vec4(0.0);
#endif
}
