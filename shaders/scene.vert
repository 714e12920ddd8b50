#version 330 core
// Scene vertices: world-space geometry (u_model places the robot), Lambert-ready normals.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
layout(location = 3) in vec2 a_uv;
layout(location = 4) in float a_layer;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_color;
out vec2 v_uv;
out float v_layer;
out float v_depth;

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  vec4 eye = u_view * world;
  v_world = world.xyz;
  v_normal = mat3(u_model) * a_normal;
  v_color = a_color;
  v_uv = a_uv;
  v_layer = a_layer;
  v_depth = -eye.z;  // distance along the optical axis: what a depth camera reports
  gl_Position = u_projection * eye;
}
