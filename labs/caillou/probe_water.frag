#version 330 core
// Probe of the water exercises at seeded random inputs: pixel i draws a point xz in [-4, 4]^2,
// a time in [0, 200] s (12 loops of the default scroll) and a plane height from a hash of
// (i, probe_seed); the scroll, tile, amplitude and step are the uniforms (the random views draw
// them, and probe_seed with them: `grade --seed N` changes every input).
//   PROBE 1: (water_height, water_displace(p, h) - p) at p = (x, y0, z)
//   PROBE 2: (water_normal at p, its length)
#ifndef PROBE
#define PROBE 1
#endif
layout(location = 0) out vec4 frag_color;

uniform vec2 u_resolution;
uniform float probe_seed;
uniform sampler2D water_height_map;
uniform float water_amplitude;
uniform float water_tile;
uniform vec2 water_scroll;
#if PROBE == 2
uniform float water_normal_step;
#endif

#include "water_displacement.glsl"
#if PROBE == 2
#include "water_normal.glsl"
#endif

// Wellons' lowbias32, as the texture generators hash: well mixed, the same on every GPU.
uint probe_hash(uint x)
{
    x ^= x >> 16; x *= 0x7feb352du;
    x ^= x >> 15; x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}
float probe_unit(inout uint state)
{
    state = probe_hash(state + 0x9e3779b9u);
    return float(state >> 8) * (1.0 / 16777216.0);
}

void main()
{
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    uint state = probe_hash(uint(pixel.y * int(u_resolution.x) + pixel.x) ^ probe_hash(uint(probe_seed)));
    vec2 xz = vec2(probe_unit(state), probe_unit(state)) * 8.0 - 4.0;
    float time = 200.0 * probe_unit(state);
    float y0 = probe_unit(state) - 0.5;
    vec3 p = vec3(xz.x, y0, xz.y);
#if PROBE == 1
    float h = water_height(water_height_map, p, time, water_scroll, water_tile, water_amplitude);
    frag_color = vec4(h, water_displace(p, h) - p);
#else
    vec3 n = water_normal(water_height_map, p, time, water_scroll, water_tile, water_amplitude, water_normal_step);
    frag_color = vec4(n, length(n));
#endif
}
