#version 330 core
// Wrap-around Lambert lighting that never goes dark, so every face reads clearly; tags are lit
// almost flat so their black and white cells keep full contrast for the detector.
in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
in vec2 v_uv;
in float v_layer;
in float v_depth;

uniform sampler2DArray u_tags;
uniform vec3 u_light_dir;  // unit vector towards the light

layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_depth;

void main() {
  vec3 n = normalize(v_normal);
  float wrap = 0.5 + 0.5 * dot(n, u_light_dir);
  vec3 base = v_color;
  float light = 0.6 + 0.4 * wrap;
  if (v_layer >= 0.0) {
    base = vec3(texture(u_tags, vec3(v_uv, v_layer)).r);
    light = 0.9 + 0.1 * wrap;
  } else if (v_layer < -1.5) {
    // Floor: 1 m checker tiles, subtle enough not to look like a tag.
    vec2 tile = floor(v_world.xy);
    float odd = mod(tile.x + tile.y, 2.0);
    base = v_color * mix(1.0, 0.9, odd);
  }
  o_color = vec4(base * light, 1.0);
  o_depth = v_depth;
}
