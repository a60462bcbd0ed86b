#version 330 core
// Probe of the shading exercises at seeded random inputs: every pixel evaluates one function at
// its own inputs and writes the result as numbers (compare = "values"), so a function tuned to
// the scene's few views, or to the default uniforms, gains nothing.
//   PROBE 1 triplanar_color: rgb = the blended colour, at random non-negative weights (sum 1)
//   PROBE 2 apply_wetness: a pair of pixels per input: (albedo, specular), (normal, shininess / 64)
//   PROBE 3 caustics: left half caustic_intensity (r), right half caustic_lighting (rgb)
//   PROBE 4 water_color: rgba at random normals (up or down), view and light directions
// The fixed view has seed 0, a random view its own ([random_views] seeds), and the scene's
// uniforms (albedo_scale, wet_band, water_level, u_time, caustic_fps, caustic_strength) are drawn
// per random view too. Texture lookups keep a smooth position field across pixels (a random
// origin per view): their mip level then follows the function's own uv, as in the scene.
#ifndef PROBE
#define PROBE 1
#endif
layout(location = 0) out vec4 frag_color;
uniform vec2 u_resolution;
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
// Three numbers in [0, 1] for a cell and a stream (independent draws of one pixel).
vec3 probe_random(vec2 cell, uint stream) {
    return vec3(probe_hash(uvec3(uvec2(cell), uint(probe_seed) * 8u + stream))) / 4294967295.0;
}
// A direction uniform over the sphere.
vec3 probe_direction(vec2 cell, uint stream) {
    vec3 r = probe_random(cell, stream);
    float z = 2.0 * r.x - 1.0, phi = 6.2831853 * r.y;
    return vec3(sqrt(1.0 - z * z) * cos(phi), z, sqrt(1.0 - z * z) * sin(phi));
}

#if PROBE == 1
#include "triplanar_projection.glsl"
uniform sampler2D pebble_albedo;
uniform float albedo_scale;
#elif PROBE == 2
#include "wetness.glsl"
uniform float wet_band;
#elif PROBE == 3
#include "caustic_frame.glsl"
#include "caustics.glsl"
uniform sampler2DArray caustics;
uniform float water_level;
uniform float u_time;
uniform float caustic_fps;
uniform float caustic_strength;
#elif PROBE == 4
#include "water.glsl"
#endif

void main()
{
    vec2 pixel = floor(gl_FragCoord.xy);
    vec3 origin = 2.0 * probe_random(vec2(0.0), 7u) - 1.0;   // one per view
#if PROBE == 1
    // Object positions 0.01 apart (a few texels per pixel at these scales), moving on all three
    // axes so that every plane's projection changes across the probe.
    vec3 pos = origin + 0.01 * vec3(pixel.x, pixel.y, 0.5 * (pixel.x + pixel.y));
    vec3 w = probe_random(pixel, 0u) + 1e-3;
    w /= w.x + w.y + w.z;
    frag_color = vec4(triplanar_color(pebble_albedo, pos, w, albedo_scale), 1.0);
#elif PROBE == 2
    vec2 cell = vec2(floor(pixel.x * 0.5), pixel.y);   // the pair's input
    vec3 r = probe_random(cell, 0u);
    float height = mix(-0.3, 0.5, r.x);                // submerged, in the band and dry
    vec3 albedo = probe_random(cell, 1u);
    vec3 normal = probe_direction(cell, 2u);
    vec3 geometric_normal = probe_direction(cell, 3u);
    float specular = 0.2 * r.y;
    float shininess = mix(4.0, 64.0, r.z);
    apply_wetness(height, wet_band, geometric_normal, albedo, normal, specular, shininess);
    frag_color = mod(pixel.x, 2.0) < 1.0 ? vec4(albedo, specular) : vec4(normal, shininess / 64.0);
#elif PROBE == 3
    vec3 light_dir = probe_direction(vec2(0.0), 6u);   // one per view, above the horizon
    light_dir.y = abs(light_dir.y);
    float half_width = 0.5 * u_resolution.x;
    if (pixel.x < half_width) {
        // World points 0.03 apart, rows from 0.1 above the water line to 0.6 below it.
        float depth = mix(-0.1, 0.6, pixel.y / max(u_resolution.y - 1.0, 1.0));
        vec3 pos = vec3(origin.x + 0.03 * pixel.x, water_level - depth, origin.z + 0.03 * pixel.y);
        float c = caustic_intensity(caustics, pos, light_dir, water_level, u_time, caustic_fps);
        frag_color = vec4(c, 0.0, 0.0, 1.0);
    } else {
        vec3 r = probe_random(pixel, 0u);
        vec3 albedo = probe_random(pixel, 1u);
        vec3 ambient = 0.4 * probe_random(pixel, 2u);
        vec3 irradiance = 2.0 * probe_random(pixel, 3u);
        float n_dot_l = 2.0 * r.x - 1.0;
        frag_color = vec4(caustic_lighting(albedo, ambient, irradiance, n_dot_l, r.y, caustic_strength), 1.0);
    }
#elif PROBE == 4
    vec3 normal = probe_direction(pixel, 0u);
    vec3 view_dir = probe_direction(pixel, 1u);
    vec3 light_dir = probe_direction(pixel, 2u);
    vec3 light_color = mix(vec3(0.5), vec3(1.5), probe_random(pixel, 3u));
    frag_color = water_color(normal, view_dir, light_dir, light_color);
#endif
}
