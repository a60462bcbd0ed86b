#version 330 core
// Probe: evaluates one offset function on a grid of view directions and writes the uv offset
// as numbers. Row j (bottom to top) is the polar angle theta_j = 89.9 deg * j / (rows - 1), so
// the top row has view_dir.z = cos(89.9 deg) = 0.0017; column i is the azimuth 360 deg * i / columns.
// PROBE 1: parallax_uv (exercise 2); PROBE 2: parallax_uv_limited (exercise 3); PROBE 3:
// tangent_space_normal (exercise 1) on a window of the normal map (see main).
// PROBE 4-9 read the brick maps themselves (a march over a constant height tells little):
// 4 parallax_mapped_normal (rgb = the normal), 5 steep, 6 POM, 7 relief, 8 cone stepping (the
// offset, as above), 9 relief_shadow (rgb = the shadow factor, the direction is the light's).
// The height map is a constant texture (h = probe_height everywhere), so the numbers depend
// only on the formula: rgba = (F(offset.x), F(offset.y), F(|offset|), 1), F(x) = sign(x) log2(1 + |x|).
// F is the identity to first order for the small offsets and a relative measure for the huge
// ones of the divide-by-z formula (|offset| reaches s h tan(89.9 deg) = 573 s h), so one
// max_abs threshold means "a few 1e-4 absolute near the normal, a few 1e-4 relative at grazing".
#ifndef PROBE
#define PROBE 1
#endif

uniform sampler2D probe_height_map;
uniform sampler2D height_map;
uniform float height_scale;
uniform vec2 u_resolution;
// 0 (fixed views): the grid above. Random views give it a seed ([random_views] seeds): then each
// pixel's view direction is random (polar angle uniform in 0..89.9 deg, any azimuth) and the uv is
// a random window of the brick height map at one texel per pixel, so h varies too and a function
// tuned to the fixed grid's constant h gains nothing.
uniform float probe_seed;

layout(location = 0) out vec4 frag_color;

#if PROBE == 1
#include "parallax.glsl"
#elif PROBE == 2
#include "parallax_limited.glsl"
#elif PROBE == 3
#include "normal_map.glsl"
uniform sampler2D normal_map;
#elif PROBE == 4
#include "normal_map.glsl"
#include "parallax_limited.glsl"
#include "parallax_normal.glsl"
uniform sampler2D normal_map;
#elif PROBE == 5
#include "steep_parallax.glsl"
#elif PROBE == 6
#include "parallax_occlusion.glsl"
#elif PROBE == 7
#include "relief_mapping.glsl"
#elif PROBE == 8
#include "cone_stepping.glsl"
uniform sampler2D cone_map;
#elif PROBE == 9
#include "relief_shadow.glsl"
#endif

float probe_compress(float x) { return sign(x) * log2(1.0 + abs(x)); }

// pcg3d (Jarzynski & Olano, "Hash Functions for GPU Rendering", 2020): integer arithmetic only,
// so the same seed gives the same inputs on every renderer.
uvec3 probe_hash(uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  return v;
}
vec3 probe_random(vec2 cell, uint stream) {
  return vec3(probe_hash(uvec3(uvec2(cell), uint(probe_seed) * 4u + stream))) / 4294967295.0;
}

vec2 probe_offset(vec2 base_uv, vec3 view_dir, sampler2D map) {
#if PROBE == 1
  return parallax_uv(base_uv, view_dir, height_scale, map) - base_uv;
#elif PROBE == 2
  return parallax_uv_limited(base_uv, view_dir, height_scale, map) - base_uv;
#elif PROBE == 5
  return parallax_uv_steep(base_uv, view_dir, height_scale, map) - base_uv;
#elif PROBE == 6
  return parallax_uv_occlusion(base_uv, view_dir, height_scale, map) - base_uv;
#elif PROBE == 7
  return relief_uv(base_uv, view_dir, height_scale, map) - base_uv;
#elif PROBE == 8
  return cone_step_uv(base_uv, view_dir, height_scale, map, cone_map) - base_uv;
#else
  return vec2(0.0);
#endif
}

void main() {
#if PROBE == 3
  // tangent_space_normal on a window of the normal map at one texel per pixel: the fixed view's
  // window starts at the map's corner, a random view's anywhere (probe_seed); rgb = the normal.
  vec2 window = probe_seed > 0.0 ? probe_random(vec2(0.0), 1u).xy : vec2(0.0);
  vec2 map_uv = window + (floor(gl_FragCoord.xy) + 0.5) / vec2(textureSize(normal_map, 0));
  frag_color = vec4(tangent_space_normal(normal_map, map_uv), 1.0);
  return;
#endif
  vec2 cell = floor(gl_FragCoord.xy);
#if PROBE >= 4
  // The brick maps at one texel per pixel, a window at the corner (fixed view) or anywhere
  // (random views), and a direction per pixel: the grid of directions, or random ones. Up to 80
  // degrees only: further down a march skips whole bricks between layers, and its answer turns
  // on the last bit of a height (equivalent writings would disagree).
  bool random_inputs = probe_seed > 0.0;
  vec2 window = random_inputs ? probe_random(vec2(0.0), 1u).xy : vec2(0.0);
  vec2 map_uv = window + (cell + 0.5) / vec2(textureSize(height_map, 0));
  vec3 r = probe_random(cell, 0u);
  float march_polar = radians(80.0) * (random_inputs ? r.x : cell.y / max(u_resolution.y - 1.0, 1.0));
  float march_azimuth = radians(360.0) * (random_inputs ? r.y : cell.x / u_resolution.x);
  vec3 dir = vec3(sin(march_polar) * cos(march_azimuth), sin(march_polar) * sin(march_azimuth), cos(march_polar));
#if PROBE == 4
  frag_color = vec4(parallax_mapped_normal(normal_map, height_map, map_uv, dir, height_scale), 1.0);
#elif PROBE == 9
  float shadow = relief_shadow(map_uv, dFdx(map_uv), dFdy(map_uv), dir, height_scale, height_map);
  frag_color = vec4(vec3(shadow), 1.0);
#else
  vec2 march = probe_offset(map_uv, dir, height_map);
  frag_color = vec4(probe_compress(march.x), probe_compress(march.y), probe_compress(length(march)), 1.0);
#endif
  return;
#endif
  float polar = radians(89.9) * cell.y / max(u_resolution.y - 1.0, 1.0);
  float azimuth = radians(360.0) * cell.x / u_resolution.x;
  vec2 offset;
  if (probe_seed > 0.0) {
    vec3 r = probe_random(cell, 0u);
    polar = radians(89.9) * r.x;
    azimuth = radians(360.0) * r.y;
    vec3 view_dir = vec3(sin(polar) * cos(azimuth), sin(polar) * sin(azimuth), cos(polar));
    vec2 base_uv = probe_random(vec2(0.0), 1u).xy + (cell + 0.5) / vec2(textureSize(height_map, 0));
    offset = probe_offset(base_uv, view_dir, height_map);
  } else {
    vec3 view_dir = vec3(sin(polar) * cos(azimuth), sin(polar) * sin(azimuth), cos(polar));
    offset = probe_offset(vec2(0.5, 0.5), view_dir, probe_height_map);
  }
  frag_color = vec4(probe_compress(offset.x), probe_compress(offset.y), probe_compress(length(offset)), 1.0);
}
