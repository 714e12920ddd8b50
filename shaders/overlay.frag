#version 330 core
// Flat colour, optionally times a texture (u_textured = 1).
in vec4 v_color;
in vec2 v_uv;

uniform sampler2D u_texture;
uniform int u_textured;

layout(location = 0) out vec4 o_color;

void main() {
  vec4 c = v_color;
  if (u_textured != 0) c *= texture(u_texture, v_uv);
  o_color = c;
}
