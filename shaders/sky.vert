#version 450 core
// Full-screen triangle whose fragments carry their viewing direction in ENU.

uniform mat3 camera_to_enu;
uniform vec2 inverse_projection_scale;  // (1 / P[0][0], 1 / P[1][1])

out vec3 v_direction_enu;

void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  v_direction_enu = camera_to_enu * vec3(corner * inverse_projection_scale, -1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}
