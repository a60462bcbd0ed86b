#version 330 core
// The water surface: its normal, then the exercise's colour and opacity.
//   TECHNIQUE <= 3: the flat plane with gentle ripples of the glue (looping with the caustics).
//   TECHNIQUE 4: the displaced grid (water.vert) with the normal of the height map by finite
//                differences (exercise 8), per fragment: finer than the grid's cells.
//   WATER_FACETS = 1 (with TECHNIQUE 4): the normal of the displaced triangles themselves, from
//                the derivatives of the interpolated position, so that the image shows the
//                displacement alone (the check of exercise 7; the viewer's key F).
//   WATER_OFF = 1: no water surface (the viewer's key W: the stone and the bed as they are).
#ifndef TECHNIQUE
#define TECHNIQUE 3
#endif
#ifndef WATER_FACETS
#define WATER_FACETS 0
#endif
#ifndef WATER_OFF
#define WATER_OFF 0
#endif
in vec3 v_pos_world;
in vec3 v_rest_pos;
layout(location = 0) out vec4 frag_color;

uniform vec3 u_eye_world;
uniform vec3 u_light_world;
uniform vec3 u_light_color;
uniform float u_time;

#include "water.glsl"

#if TECHNIQUE >= 4 && !WATER_FACETS
uniform sampler2D water_height_map;
uniform float water_amplitude;
uniform float water_tile;
uniform vec2 water_scroll;
uniform float water_normal_step;  // world units

#include "water_displacement.glsl"
#include "water_normal.glsl"
#elif TECHNIQUE < 4
uniform float caustic_fps;
#endif

void main()
{
#if WATER_OFF
    // Nothing else: llvmpipe runs a shader to its end even past a discard (masked), so the water's
    // normal and colour would still cost their full price for fragments thrown away.
    discard;
#elif TECHNIQUE >= 4 && WATER_FACETS
    vec3 normal = normalize(cross(dFdx(v_pos_world), dFdy(v_pos_world)));
    normal = normal.y < 0.0 ? -normal : normal;   // facing +y whichever way the screen axes turn
#elif TECHNIQUE >= 4
    vec3 normal = water_normal(water_height_map, v_rest_pos, u_time, water_scroll, water_tile, water_amplitude,
                               water_normal_step);
#else
    // Ripples loop with the caustics: whole cycles per 32-frame loop.
    float phase = 6.2831853 * mod(u_time, 32.0 / caustic_fps) / (32.0 / caustic_fps);
    vec2 p = v_pos_world.xz;
    vec3 normal = normalize(vec3(0.04 * sin(7.0 * p.x + 3.0 * p.y + phase),
                                 1.0,
                                 0.04 * sin(6.0 * p.y - 2.0 * p.x + 2.0 * phase)));
#endif
#if !WATER_OFF
    vec3 view_dir = normalize(u_eye_world - v_pos_world);
    vec3 light_dir = normalize(u_light_world - v_pos_world);
    frag_color = water_color(normal, view_dir, light_dir, u_light_color);
#endif
}
