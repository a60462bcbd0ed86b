// Exercise "water" (surface de l'eau).
// normal: the water's normal (world, facing +y); view_dir: towards the eye; light_dir: towards
// the light (all unit). Returns the colour and the opacity (alpha < 1) blended over the pebble.
const vec3 WATER_BODY_COLOR = vec3(0.015, 0.07, 0.08);
const vec3 WATER_SKY_COLOR = vec3(0.55, 0.68, 0.80);

vec4 water_color(vec3 normal, vec3 view_dir, vec3 light_dir, vec3 light_color)
{
    // TODO: n_v = the normal turned towards the viewer (-normal when dot(normal, view_dir) < 0).
    // F = 0.02 + 0.98 * pow(1 - max(dot(n_v, view_dir), 0), 5)              (Schlick)
    // body = WATER_BODY_COLOR * light_color * (0.35 + 0.65 * max(dot(normal, light_dir), 0))
    // rgb = mix(body, WATER_SKY_COLOR, F)
    //     + light_color * 0.8 * pow(max(dot(n_v, H), 0), 120) when dot(n_v, light_dir) >= 0,
    //       H = normalize(light_dir + view_dir)
    // alpha = mix(0.12, 0.9, F).
    // The default below is a flat, half-transparent blue.
    return vec4(WATER_BODY_COLOR, 0.5);
}
