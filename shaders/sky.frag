#version 450 core
// Clear-sky gradient from the horizon to the zenith (or a user's sky map), down to the geometric horizon of the sensor's
// height (a ray that dips below level but passes over the earth's limb sees sky); below it (where
// no terrain or sea was drawn, e.g. outside the DEM) a dark "no data" colour.

in vec3 v_direction_enu;

uniform vec3 horizon_radiance;
uniform vec3 zenith_radiance;
uniform float horizon_dip_sin;  // sine of the horizon's dip below level, sqrt(2 h / R) for h << R
uniform bool use_sky_map;       // a user's sky (render/terrain_pass.hpp kSkyMapUnit)
layout(binding = 7) uniform samplerCube sky_map;

layout(location = 0) out vec4 out_visual;

void main() {
  vec3 direction = normalize(v_direction_enu);
  vec3 above = use_sky_map ? texture(sky_map, direction).rgb
                            : mix(horizon_radiance, zenith_radiance, pow(max(direction.z, 0.0), 0.5));
  vec3 colour = direction.z >= -horizon_dip_sin ? above : vec3(0.02, 0.025, 0.03);
  out_visual = vec4(colour, 1.0);
}
