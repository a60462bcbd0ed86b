#version 330 core
// Probes: evaluate one exercise function on a grid of inputs and write the raw result (the check
// compares numbers, compare = "values"). PROBE selects the function:
//   1  blend_albedo over the whole uv square (the can unrolled: u across, v up)
//   2  phong_lighting over light and view directions, inputs not unit length
//   3  phong_per_material over 4 x 4 cells of blend weights, each sweeping the view across the
//      mirror direction
in vec2 v_grid;
layout(location = 0) out vec4 frag_color;

#if PROBE == 1
uniform sampler2D label_decal;
uniform sampler2D brushed_metal;
uniform sampler2D rust;
uniform sampler2D blend_map;
#endif
#if PROBE == 3
uniform float label_ambient, label_diffuse, label_specular, label_shininess, label_metallic;
uniform float metal_ambient, metal_diffuse, metal_specular, metal_shininess, metal_metallic;
uniform float rust_ambient, rust_diffuse, rust_specular, rust_shininess, rust_metallic;
#endif

#include "phong_material.glsl"
#include "blend_albedo.glsl"
#include "phong_lighting.glsl"
#include "phong_per_material.glsl"

const float PI = 3.14159265;

// 0 (fixed views): the grids below. Random views give it a seed ([random_views] seeds): PROBE 2
// and 3 then draw every input per pixel instead (directions over the sphere, the eye above the
// surface, lengths 0.2..4, PROBE 2's material and light colour too), so a function tuned to the
// fixed grids gains nothing. PROBE 1 reads a random window of the maps at full detail.
uniform float probe_seed;

// pcg3d (Jarzynski & Olano, "Hash Functions for GPU Rendering", 2020): integer arithmetic only,
// so the same seed gives the same inputs on every renderer.
uvec3 probe_hash(uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  return v;
}
vec3 probe_random(uint stream) {
  return vec3(probe_hash(uvec3(uvec2(gl_FragCoord.xy), uint(probe_seed) * 8u + stream))) / 4294967295.0;
}
// A direction uniform over the sphere, scaled to a length in 0.2..4.
vec3 probe_random_vector(uint stream) {
  vec3 r = probe_random(stream);
  float z = 2.0 * r.x - 1.0, phi = 2.0 * PI * r.y;
  return mix(0.2, 4.0, r.z) * vec3(sqrt(1.0 - z * z) * cos(phi), sqrt(1.0 - z * z) * sin(phi), z);
}
// to_eye on the normal's side (the eye always sees the surface it shades).
vec3 probe_random_eye(vec3 normal, uint stream) {
  vec3 v = probe_random_vector(stream);
  return dot(v, normal) < 0.0 ? -v : v;
}

// A direction in the xz plane at `angle` from +x toward +z (the normal is +z), lifted by `lift`
// along y, scaled to `length`: the lighting functions must normalise it.
vec3 probe_direction(float angle, float lift, float length) {
  return length * normalize(vec3(cos(angle), lift, sin(angle)));
}

void main() {
#if PROBE == 1
  // Random views: a random window of the maps at one texel per pixel (the grid sees the whole
  // square at one pixel per 8 texels), so the decal's offset and mirroring are read at full detail.
  // The window overlaps the label patch (u 0.045..0.255, v 0.33..0.57: lab.toml's label_decal and
  // blend_map), where a decal mistake shows; elsewhere the decal's weight is 0.
  vec2 uv = v_grid;
  if (probe_seed > 0.0) {
    vec2 r = vec2(probe_hash(uvec3(0u, 0u, uint(probe_seed) * 8u + 7u)).xy) / 4294967295.0;
    vec2 size = vec2(64.0) / vec2(textureSize(blend_map, 0));
    vec2 window = mix(vec2(0.045, 0.33) - 0.3 * size, vec2(0.255, 0.57) - 0.7 * size, r);
    uv = window + (floor(gl_FragCoord.xy) + 0.5) / vec2(textureSize(blend_map, 0));
  }
  vec3 value = blend_albedo(uv, label_decal, brushed_metal, rust, blend_map);
#elif PROBE == 2
  // Light elevation from -15 to 195 degrees: below the horizon at both ends (no highlight there).
  // View from 10 to 170 degrees, always above the surface.
  vec3 normal = vec3(0.0, 0.0, 0.8);
  vec3 to_light = probe_direction(radians(mix(-15.0, 195.0, v_grid.x)), 0.2, 3.0);
  vec3 to_eye = probe_direction(radians(mix(170.0, 10.0, v_grid.y)), -0.1, 2.5);
  PhongMaterial material = phong_material(vec3(0.8, 0.5, 0.3), 0.1, 0.7, 0.6, 12.0, 0.5);
  vec3 light_color = vec3(1.0, 0.9, 0.8);
  if (probe_seed > 0.0) {
    normal = probe_random_vector(0u);
    to_light = probe_random_vector(1u);
    to_eye = probe_random_eye(normal, 2u);
    vec3 k = probe_random(3u), m = probe_random(4u);
    material = phong_material(probe_random(5u), 0.3 * k.x, k.y, k.z, mix(1.0, 256.0, m.x * m.x), m.y);
    light_color = mix(vec3(0.2), vec3(1.5), probe_random(6u));
  }
  vec3 value = phong_lighting(normal, to_light, to_eye, light_color, material);
#elif PROBE == 3
  vec2 cell = floor(v_grid * 4.0);
  vec2 local = fract(v_grid * 4.0);
  float a = cell.x / 3.0;
  float b = cell.y / 3.0;
  vec3 weights = vec3(a * (1.0 - b), b, (1.0 - a) * (1.0 - b));   // sums to 1
  vec3 normal = vec3(0.0, 0.0, 1.3);
  vec3 to_light = probe_direction(radians(60.0), 0.0, 2.0);
  // The mirror direction is at 120 degrees; local.x sweeps 80..160, local.y tilts out of plane.
  vec3 to_eye = probe_direction(radians(mix(80.0, 160.0, local.x)), mix(-0.4, 0.4, local.y), 3.0);
  if (probe_seed > 0.0) {
    vec3 w = probe_random(7u);
    weights = w / max(w.x + w.y + w.z, 1e-6);
    normal = probe_random_vector(0u);
    to_light = probe_random_vector(1u);
    to_eye = probe_random_eye(normal, 2u);
  }
  PhongMaterial label = phong_material(vec3(0.9, 0.8, 0.6), label_ambient, label_diffuse,
                                       label_specular, label_shininess, label_metallic);
  PhongMaterial metal = phong_material(vec3(0.7, 0.72, 0.75), metal_ambient, metal_diffuse,
                                       metal_specular, metal_shininess, metal_metallic);
  PhongMaterial rusty = phong_material(vec3(0.45, 0.2, 0.08), rust_ambient, rust_diffuse,
                                       rust_specular, rust_shininess, rust_metallic);
  vec3 value = phong_per_material(normal, to_light, to_eye, vec3(1.0), weights, label, metal, rusty);
#else
  vec3 value = vec3(0.0);
#endif
  frag_color = vec4(value, 1.0);
}
