#version 330 core
// The pebble, shaded with the exercise functions. TECHNIQUE selects how far the program goes
// (the report's progression and the checks share this glue):
//   0 planar projection from above, 1 triplanar, 2 + wetness, 3 + caustics (the full program).
// PLAIN_ALBEDO = 1 replaces the textured albedo by a uniform grey so that the caustic checks see
// the light pattern, not the stone's speckle.
#ifndef TECHNIQUE
#define TECHNIQUE 3
#endif
#ifndef PLAIN_ALBEDO
#define PLAIN_ALBEDO 0
#endif

in vec3 v_pos_object;
in vec3 v_normal_object;
in vec3 v_pos_world;
layout(location = 0) out vec4 frag_color;

uniform mat3 u_normal_matrix;
uniform vec3 u_eye_world;
uniform vec3 u_light_world;
uniform vec3 u_light_color;
uniform float u_time;

uniform sampler2D pebble_albedo;
uniform sampler2DArray caustics;

uniform float albedo_scale;      // texture repeats per object unit
uniform float bump_strength;     // amplitude of the glue's procedural bumps
uniform float water_level;       // world y of the water plane
uniform float wet_band;          // height of the wet band above the water line
uniform float caustic_fps;       // frames per second of the 32-frame caustic loop
uniform float caustic_strength;  // k in (1 + k C)
uniform vec3 ambient;            // ambient light

#include "triplanar_weights.glsl"
#include "triplanar_projection.glsl"
#include "wetness.glsl"
#include "caustic_frame.glsl"
#include "caustics.glsl"

// Fine grain on the stone (object space, so it sticks to it): the perturbed normal that wetness
// flattens. Built here, not in an exercise, so every check sees the same grain: two octaves of
// value noise (its analytic gradient), an irregular fine relief; sums of a few sine waves read as
// stripes or a woven pattern instead.
float pebble_hash(vec3 p)
{
    p = fract(p * 0.3183099 + 0.1);
    p *= 17.0;
    return fract(p.x * p.y * p.z * (p.x + p.y + p.z));
}

vec3 pebble_noise_gradient(vec3 x)
{
    vec3 i = floor(x), w = fract(x);
    vec3 u = w * w * (3.0 - 2.0 * w), du = 6.0 * w * (1.0 - w);
    float a = pebble_hash(i), b = pebble_hash(i + vec3(1, 0, 0)), c = pebble_hash(i + vec3(0, 1, 0));
    float d = pebble_hash(i + vec3(1, 1, 0)), e = pebble_hash(i + vec3(0, 0, 1)), f = pebble_hash(i + vec3(1, 0, 1));
    float g = pebble_hash(i + vec3(0, 1, 1)), h = pebble_hash(i + vec3(1, 1, 1));
    float k1 = b - a, k2 = c - a, k3 = e - a, k4 = a - b - c + d, k5 = a - c - e + g, k6 = a - b - e + f;
    float k7 = -a + b + c - d + e - f - g + h;
    return du * vec3(k1 + k4 * u.y + k6 * u.z + k7 * u.y * u.z,
                     k2 + k5 * u.z + k4 * u.x + k7 * u.z * u.x,
                     k3 + k6 * u.x + k5 * u.y + k7 * u.x * u.y);
}

vec3 pebble_bumped_normal(vec3 p, vec3 n)
{
    vec3 g = pebble_noise_gradient(p * 23.0) + 0.6 * pebble_noise_gradient(p * 61.0 + 7.3);
    g -= dot(g, n) * n;
    return normalize(n + 0.6 * bump_strength * g);
}

void main()
{
    vec3 n_object = normalize(v_normal_object);
#if TECHNIQUE == 0
    vec3 albedo = texture(pebble_albedo, v_pos_object.xz * albedo_scale).rgb;
#else
    vec3 albedo = triplanar_color(pebble_albedo, v_pos_object, triplanar_weights(n_object), albedo_scale);
#endif
#if PLAIN_ALBEDO
    albedo = vec3(0.35);
#endif
    vec3 geometric_normal = normalize(u_normal_matrix * n_object);
    vec3 normal = normalize(u_normal_matrix * pebble_bumped_normal(v_pos_object, n_object));
    float specular = 0.04;
    float shininess = 12.0;
#if TECHNIQUE >= 2
    apply_wetness(v_pos_world.y - water_level, wet_band, geometric_normal, albedo, normal, specular, shininess);
#endif
    vec3 light_dir = normalize(u_light_world - v_pos_world);
    vec3 view_dir = normalize(u_eye_world - v_pos_world);
    float n_dot_l = dot(normal, light_dir);
    float caustic = 0.0;
#if TECHNIQUE >= 3
    caustic = caustic_intensity(caustics, v_pos_world, light_dir, water_level, u_time, caustic_fps);
#endif
    vec3 color = caustic_lighting(albedo, ambient, u_light_color, n_dot_l, caustic, caustic_strength);
    vec3 half_dir = normalize(light_dir + view_dir);
    color += u_light_color * specular * step(0.0, n_dot_l) * pow(max(dot(normal, half_dir), 0.0), shininess);
    frag_color = vec4(color, 1.0);
}
