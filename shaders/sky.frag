#version 450 core
// Clear-sky gradient from the horizon to the zenith; below the horizon (where no terrain was
// drawn, e.g. outside the DEM) a dark "no data" colour.

in vec3 v_direction_enu;

uniform vec3 horizon_radiance;
uniform vec3 zenith_radiance;

layout(location = 0) out vec4 out_visual;

void main() {
  vec3 direction = normalize(v_direction_enu);
  vec3 colour = direction.z >= 0.0
                    ? mix(horizon_radiance, zenith_radiance, pow(direction.z, 0.5))
                    : vec3(0.02, 0.025, 0.03);
  out_visual = vec4(colour, 1.0);
}
