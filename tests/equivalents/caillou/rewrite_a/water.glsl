vec4 water_color(vec3 normal, vec3 view_dir, vec3 light_dir, vec3 light_color)
{
    float c = abs(dot(normal, view_dir));
    vec3 n_v = normal * sign(dot(normal, view_dir) + 1e-20);
    float m = 1.0 - c;
    float fresnel = 0.02 + 0.98 * (m * m) * (m * m) * m;
    vec3 body = vec3(0.015, 0.07, 0.08) * light_color * (0.35 + 0.65 * max(dot(normal, light_dir), 0.0));
    vec3 rgb = body + (vec3(0.55, 0.68, 0.80) - body) * fresnel;
    if (dot(n_v, light_dir) >= 0.0)
        rgb += 0.8 * light_color * pow(max(dot(n_v, normalize(light_dir + view_dir)), 0.0), 120.0);
    return vec4(rgb, 0.12 + 0.78 * fresnel);
}
