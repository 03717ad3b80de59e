#version 450 core
// Boats' fragments: range as the terrain's; the G-buffer's surface gets the facet normal and the
// vessel_hull material class, so the ladar and IR passes see the hull with that class's laser
// reflectance, temperature and emissivity (data/materials/materials.csv); visual (WITH_VISUAL):
// the class's albedo lit by the sun and the sky, hazed like the terrain.

in vec3 v_position_rel_m;
in vec3 v_normal_enu;

uniform float max_range_m;
uniform vec3 sun_direction_enu;
uniform vec3 horizon_radiance;
uniform float visibility_m;
uniform vec3 albedo;
uniform float material_class;

layout(location = 0) out vec4 out_visual;
layout(location = 1) out float out_range_m;
layout(location = 2) out vec4 out_surface;
layout(location = 3) out vec4 out_blend;  // one class, no region variation

void main() {
  float range_m = length(v_position_rel_m);
  if (range_m > max_range_m) discard;
  out_range_m = range_m;
  vec3 normal = normalize(v_normal_enu);
  // Facets seen from inside (a deck seen from below the waterline) face the camera regardless.
  if (dot(normal, v_position_rel_m) > 0.0) normal = -normal;
  out_surface = vec4(normal, material_class);
  out_blend = vec4(255.0, 0.0, 0.0, 0.0);
#ifdef WITH_VISUAL
  float direct = max(dot(normal, sun_direction_enu), 0.0) * step(0.0, sun_direction_enu.z);
  float sky = 0.25 * (0.5 + 0.5 * normal.z);
  float transmittance = exp(-3.912 * range_m / visibility_m);
  out_visual = vec4(mix(horizon_radiance, albedo * (direct + sky), transmittance), 1.0);
#else
  out_visual = vec4(0.0);
#endif
}
