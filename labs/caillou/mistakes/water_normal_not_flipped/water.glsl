// Known mistake 'water_normal_not_flipped' (normal not turned to the viewer); everything else is the reference.
// Exercise "water" (surface de l'eau).
// Colour and opacity of the transparent water plane, blended over the pebble (alpha blending,
// drawn after opaque geometry). normal: the surface normal (world, facing +y); view_dir: from the
// surface towards the eye; light_dir: towards the light. Seen from below, the surface faces the
// other way, so the Fresnel term uses the normal turned towards the viewer.
//   F = 0.02 + 0.98 * (1 - max(dot(n_v, V), 0))^5      (Schlick, water F0 = 0.02)
//   body = WATER_BODY_COLOR * light_color * (0.35 + 0.65 * max(dot(normal, L), 0))
//   rgb = mix(body, WATER_SKY_COLOR, F) + light_color * 0.8 * max(dot(n_v, H), 0)^120 (if n_v.L > 0)
//   alpha = mix(0.12, 0.9, F)      (more opaque at grazing angles, never fully opaque)
const vec3 WATER_BODY_COLOR = vec3(0.015, 0.07, 0.08);
const vec3 WATER_SKY_COLOR = vec3(0.55, 0.68, 0.80);

vec4 water_color(vec3 normal, vec3 view_dir, vec3 light_dir, vec3 light_color)
{
    vec3 n_view = normal;
    float cos_view = max(dot(n_view, view_dir), 0.0);
    float fresnel = 0.02 + 0.98 * pow(1.0 - cos_view, 5.0);
    vec3 body = WATER_BODY_COLOR * light_color * (0.35 + 0.65 * max(dot(normal, light_dir), 0.0));
    vec3 rgb = mix(body, WATER_SKY_COLOR, fresnel);
    vec3 half_dir = normalize(light_dir + view_dir);
    float lit = step(0.0, dot(n_view, light_dir));
    rgb += light_color * 0.8 * lit * pow(max(dot(n_view, half_dir), 0.0), 120.0);
    return vec4(rgb, mix(0.12, 0.9, fresnel));
}
