#version 450 core
// Billboard puffs' fragments (render/puff_pass.hpp), drawn back to front behind the opaque
// depth without writing it, each with opacity a = 1 - exp(-tau W(s)), W(s) = (1 + cos pi s) / 2
// at s = distance from the centre / radius, blended "over" (premultiplied): the visual image
// gets the lit source hazed like the terrain; the veil attachment the infrared sources (MWIR,
// LWIR), the laser reflectance and the coverage 1 - prod(1 - a); the veil range attachment the
// range, all premultiplied, so that the infrared and the ladar compose them with the surface.

in vec3 v_position_rel_m;
in vec2 v_corner;
flat in vec4 v_optics;
flat in vec3 v_visual;

uniform float max_range_m;
uniform vec3 horizon_radiance;
uniform float visibility_m;

layout(location = 0) out vec4 out_visual;
layout(location = 4) out vec4 out_veil;
layout(location = 5) out vec4 out_veil_range;

const float kPi = 3.14159265358979;

void main() {
  float s = length(v_corner);
  if (s >= 1.0) discard;
  float range_m = length(v_position_rel_m);
  if (range_m > max_range_m) discard;
  float alpha = 1.0 - exp(-v_optics.x * 0.5 * (1.0 + cos(kPi * s)));
  float transmittance = exp(-3.912 * range_m / visibility_m);
  out_visual = vec4(mix(horizon_radiance, v_visual, transmittance) * alpha, alpha);
  out_veil = vec4(v_optics.z * alpha, v_optics.w * alpha, v_optics.y * alpha, alpha);
  out_veil_range = vec4(range_m * alpha, 0.0, 0.0, alpha);
}
