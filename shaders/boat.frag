#version 450 core
// Boats' fragments (vessel/appearance.hpp): range as the terrain's; the G-buffer's surface gets
// the facet normal and the part's material code, its blend attachment the fragment's
// temperature (the part's, raised by the boat's hot spots) where land writes a region
// variation (lcc/surface_blend.hpp), so the ladar and IR passes see each part's laser BRDF,
// emissivity and temperature; visual (WITH_VISUAL): the part's albedo lit by the sun and the
// sky with its normalised Blinn-Phong highlight, hazed like the terrain.

in vec3 v_position_rel_m;
in vec3 v_normal_enu;
in vec3 v_position_body_m;
flat in vec3 v_albedo;
flat in vec4 v_material;
flat in int v_boat;

uniform float max_range_m;
uniform vec3 sun_direction_enu;
uniform vec3 horizon_radiance;
uniform float visibility_m;
const int kMaxHotSpots = 32;  // vessel::kMaxHotSpots
uniform int hot_spot_count;
uniform vec4 hot_spot_where[kMaxHotSpots];  // body-frame centre, radius
uniform vec4 hot_spot_what[kMaxHotSpots];   // temperature (K), boat

layout(location = 0) out vec4 out_visual;
layout(location = 1) out float out_range_m;
layout(location = 2) out vec4 out_surface;
layout(location = 3) out vec4 out_blend;  // no second class; the temperature in channel 2

float surface_temperature() {
  float part = v_material.y, t = part;
  for (int k = 0; k < hot_spot_count; ++k) {
    if (int(hot_spot_what[k].y + 0.5) != v_boat) continue;
    vec3 d = v_position_body_m - hot_spot_where[k].xyz;
    float r = hot_spot_where[k].w;
    t = max(t, part + (hot_spot_what[k].x - part) * exp(-dot(d, d) / (r * r)));
  }
  return t;
}

void main() {
  float range_m = length(v_position_rel_m);
  if (range_m > max_range_m) discard;
  out_range_m = range_m;
  vec3 normal = normalize(v_normal_enu);
  // Facets seen from inside (a deck seen from below the waterline) face the camera regardless.
  if (dot(normal, v_position_rel_m) > 0.0) normal = -normal;
  out_surface = vec4(normal, v_material.x);
  out_blend = vec4(255.0, 0.0, surface_temperature(), 0.0);
#ifdef WITH_VISUAL
  float sun_up = step(0.0, sun_direction_enu.z);
  float direct = max(dot(normal, sun_direction_enu), 0.0) * sun_up;
  float sky = 0.25 * (0.5 + 0.5 * normal.z);
  vec3 to_eye = -v_position_rel_m / max(range_m, 1e-6);
  vec3 half_vector = normalize(sun_direction_enu + to_eye);
  float shininess = v_material.w;
  float highlight = v_material.z * (shininess + 8.0) / 8.0 *
                    pow(max(dot(normal, half_vector), 0.0), shininess) * direct;
  float transmittance = exp(-3.912 * range_m / visibility_m);
  out_visual = vec4(mix(horizon_radiance, v_albedo * (direct + sky) + vec3(highlight), transmittance), 1.0);
#else
  out_visual = vec4(0.0);
#endif
}
