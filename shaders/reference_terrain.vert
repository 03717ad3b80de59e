#version 450 core
// Reference terrain: vertices arrive camera-relative (ENU minus camera, computed in double on
// the CPU), so nothing here loses precision far from the scene origin.

layout(location = 0) in vec3 position_rel_m;  // vertex - camera, ENU metres
layout(location = 1) in vec3 normal_enu;
layout(location = 2) in float height_m;       // above the ellipsoid
layout(location = 3) in float slope_deg;

uniform mat4 view_projection;  // camera-relative ENU -> clip (reversed-Z, infinite far)

out vec3 v_position_rel_m;
out vec3 v_normal_enu;
out float v_height_m;
out float v_slope_deg;

void main() {
  v_position_rel_m = position_rel_m;
  v_normal_enu = normal_enu;
  v_height_m = height_m;
  v_slope_deg = slope_deg;
  gl_Position = view_projection * vec4(position_rel_m, 1.0);
}
