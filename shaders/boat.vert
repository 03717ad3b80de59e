#version 450 core
// Boats (render/boat_pass.hpp): hull triangles made camera-relative in double on the CPU, each
// vertex with its facet's normal.

layout(location = 0) in vec3 position_rel_m;  // vertex - camera, ENU metres
layout(location = 1) in vec3 normal_enu;

uniform mat4 view_projection;

out vec3 v_position_rel_m;
out vec3 v_normal_enu;

void main() {
  v_position_rel_m = position_rel_m;
  v_normal_enu = normal_enu;
  gl_Position = view_projection * vec4(position_rel_m, 1.0);
}
