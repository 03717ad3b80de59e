#version 450 core
// Boats (render/boat_pass.hpp): hull triangles made camera-relative in double on the CPU, each
// vertex with its facet's normal, its place on the hull (body frame) and its part's material.

layout(location = 0) in vec3 position_rel_m;  // vertex - camera, ENU metres
layout(location = 1) in vec3 normal_enu;
layout(location = 2) in vec3 position_body_m;
layout(location = 3) in vec3 albedo;
layout(location = 4) in vec4 material;  // code, part temperature (K), specular, shininess
layout(location = 5) in float boat;

uniform mat4 view_projection;

out vec3 v_position_rel_m;
out vec3 v_normal_enu;
out vec3 v_position_body_m;
flat out vec3 v_albedo;
flat out vec4 v_material;
flat out int v_boat;

void main() {
  v_position_rel_m = position_rel_m;
  v_normal_enu = normal_enu;
  v_position_body_m = position_body_m;
  v_albedo = albedo;
  v_material = material;
  v_boat = int(boat + 0.5);
  gl_Position = view_projection * vec4(position_rel_m, 1.0);
}
