#version 330 core
// The river bed seen through the water: sand and gravel (glue only), lit like the pebble: from
// TECHNIQUE 3 on with the exercises' caustics on the light, and dimmed and tinted by the water
// above it (red is absorbed first), so that the water reads as clear but deep.
#ifndef TECHNIQUE
#define TECHNIQUE 3
#endif
in vec3 v_pos_world;
layout(location = 0) out vec4 frag_color;

uniform vec3 u_light_world;
uniform vec3 u_light_color;
uniform float u_time;
uniform sampler2D river_bed;
uniform float water_level;
uniform vec3 ambient;
#if TECHNIQUE >= 3
uniform sampler2DArray caustics;
uniform float caustic_fps;
uniform float caustic_strength;

#include "caustic_frame.glsl"
#include "caustics.glsl"
#endif

const float BED_TILES_PER_UNIT = 0.35;
const vec3 WATER_ABSORPTION = vec3(0.7, 0.25, 0.2);    // per world unit of depth, r g b

void main()
{
    vec3 albedo = texture(river_bed, v_pos_world.xz * BED_TILES_PER_UNIT).rgb;
    vec3 light_dir = normalize(u_light_world - v_pos_world);
    float n_dot_l = light_dir.y;   // the bed faces +y
    float depth = max(water_level - v_pos_world.y, 0.0);
#if TECHNIQUE >= 3
    float caustic = caustic_intensity(caustics, v_pos_world, light_dir, water_level, u_time, caustic_fps);
    // Half the stone's strength: deeper down, the focused light spreads (and the bed would
    // otherwise show the caustic texture's cells as a tiled floor).
    vec3 color = caustic_lighting(albedo, ambient, u_light_color, n_dot_l, caustic, 0.5 * caustic_strength);
#else
    vec3 color = albedo * (ambient + u_light_color * max(n_dot_l, 0.0));
#endif
    frag_color = vec4(color * exp(-WATER_ABSORPTION * depth), 1.0);
}
