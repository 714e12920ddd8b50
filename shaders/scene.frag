#version 330 core
// Wrap-around Lambert lighting that never goes dark, so every face reads clearly; tags are lit
// almost flat so their black and white cells keep full contrast for the detector.
//
// SURFACE says which surfaces a program shades: 0 (the default) every kind, chosen per fragment by
// v_layer; 1 flat faces, 2 the floor, 3 the tags. SceneRenderer draws each kind as its own batch
// with its own program, so a fragment runs only its own branch (llvmpipe executes both sides of
// a branch); the arithmetic of each kind is the same function in every variant.
#ifndef SURFACE
#define SURFACE 0
#endif
// SHADED 1 lights the scene as a camera sees it (kinect.rgb shading, engine/sensors/
// camera_effects.h): a lamp at the eye whose light falls off with distance and with the angle of
// the face, over a dim room light from u_light_dir; tags are lit like everything else, so a far
// or oblique tag loses contrast. SHADED 0 is the flat look of before, bit for bit.
#ifndef SHADED
#define SHADED 0
#endif

in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
in vec2 v_uv;
in float v_layer;
in float v_depth;

uniform sampler2DArray u_tags;
uniform vec3 u_light_dir;  // unit vector towards the light
uniform vec3 u_eye;        // the camera's position (SHADED: where the lamp is)
uniform float u_lamp_reach;  // m at which the lamp's light has fallen to half (SHADED)

layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_depth;

void shade_tag(float wrap, inout vec3 base, inout float light) {
  base = vec3(texture(u_tags, vec3(v_uv, v_layer)).r);
  light = 0.9 + 0.1 * wrap;
}

// Floor: 1 m checker tiles, subtle enough not to look like a tag.
void shade_floor(inout vec3 base) {
  vec2 tile = floor(v_world.xy);
  float odd = mod(tile.x + tile.y, 2.0);
  base = v_color * mix(1.0, 0.9, odd);
}

float camera_light(vec3 n, float wrap) {
  vec3 to_eye = u_eye - v_world;
  float d2 = dot(to_eye, to_eye);
  float facing = max(dot(n, to_eye * inversesqrt(max(d2, 1e-6))), 0.0);
  float r2 = u_lamp_reach * u_lamp_reach;
  float lamp = facing * r2 / (r2 + d2);
  return 0.15 + 0.3 * wrap + 0.75 * lamp;
}

void main() {
  vec3 n = normalize(v_normal);
  float wrap = 0.5 + 0.5 * dot(n, u_light_dir);
  vec3 base = v_color;
  float light = 0.6 + 0.4 * wrap;
#if SURFACE == 0
  if (v_layer >= 0.0) shade_tag(wrap, base, light);
  else if (v_layer < -1.5) shade_floor(base);
#elif SURFACE == 2
  shade_floor(base);
#elif SURFACE == 3
  shade_tag(wrap, base, light);
#endif
#if SHADED
  o_color = vec4(min(base * camera_light(n, wrap), vec3(1.0)), 1.0);
#else
  o_color = vec4(base * light, 1.0);
#endif
  o_depth = v_depth;
}
