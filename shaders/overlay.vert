#version 330 core
// Overlay vertices: world-space lines and triangles with a colour each (scan rays, trail, marks),
// or a textured quad on the floor (the cost-map).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
layout(location = 2) in vec2 a_uv;

uniform mat4 u_view;
uniform mat4 u_projection;

out vec4 v_color;
out vec2 v_uv;

void main() {
  v_color = a_color;
  v_uv = a_uv;
  gl_Position = u_projection * u_view * vec4(a_position, 1.0);
}
