#version 330 core
// The water surface: a grid raised to water_level (one uniform drives both the plane and the
// shading) and, from TECHNIQUE 4 on, displaced per vertex by the scrolling height map
// (exercise 7, compiled into this vertex shader: GPU Gems 2, ch. 18).
#ifndef TECHNIQUE
#define TECHNIQUE 3
#endif
layout(location = 0) in vec3 a_position;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform float water_level;

out vec3 v_pos_world;   // the displaced surface point
out vec3 v_rest_pos;    // where it was on the flat plane: the fragment's normal is taken there

#if TECHNIQUE >= 4
uniform float u_time;
uniform sampler2D water_height_map;
uniform float water_amplitude;   // world units
uniform float water_tile;        // height-map tiles per world unit
uniform vec2 water_scroll;       // tiles per second

#include "water_displacement.glsl"
#endif

void main()
{
    vec4 world = u_model * vec4(a_position, 1.0);
    world.y += water_level;
    v_rest_pos = world.xyz;
#if TECHNIQUE >= 4
    float height = water_height(water_height_map, world.xyz, u_time, water_scroll, water_tile, water_amplitude);
    world.xyz = water_displace(world.xyz, height);
#endif
    v_pos_world = world.xyz;
    gl_Position = u_projection * u_view * world;
}
