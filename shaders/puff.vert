#version 450 core
// Billboard puffs (render/puff_pass.hpp): one camera-facing quad an instance, its corners from
// the puff's camera-relative centre and radius.

layout(location = 0) in vec4 centre_radius;  // centre - camera (ENU metres), radius
layout(location = 1) in vec4 optics;         // optical depth, laser reflectance, MWIR and LWIR source radiance
layout(location = 2) in vec3 visual_source;  // lit visual radiance (relative)

uniform mat4 view_projection;

out vec3 v_position_rel_m;
out vec2 v_corner;
flat out vec4 v_optics;
flat out vec3 v_visual;

const vec2 kCorners[4] = vec2[](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(1.0, 1.0));

void main() {
  vec3 centre = centre_radius.xyz;
  vec3 towards = normalize(centre);
  vec3 right = cross(towards, vec3(0.0, 0.0, 1.0));
  right = dot(right, right) > 1e-8 ? normalize(right) : vec3(1.0, 0.0, 0.0);
  vec3 up = cross(right, towards);
  v_corner = kCorners[gl_VertexID];
  v_position_rel_m = centre + centre_radius.w * (v_corner.x * right + v_corner.y * up);
  v_optics = optics;
  v_visual = visual_source;
  gl_Position = view_projection * vec4(v_position_rel_m, 1.0);
}
