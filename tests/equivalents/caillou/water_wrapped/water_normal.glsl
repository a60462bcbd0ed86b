// The gradient first, then the normal of the height field y = H(x, z): (-grad H, 1) normalised,
// written with inversesqrt.
vec3 water_normal(sampler2D height_map, vec3 pos_world, float time, vec2 scroll, float tile, float amplitude,
                  float step)
{
    float inv_span = 0.5 / step;
    vec2 gradient = vec2(
        water_height(height_map, pos_world + vec3(step, 0.0, 0.0), time, scroll, tile, amplitude)
            - water_height(height_map, pos_world - vec3(step, 0.0, 0.0), time, scroll, tile, amplitude),
        water_height(height_map, pos_world + vec3(0.0, 0.0, step), time, scroll, tile, amplitude)
            - water_height(height_map, pos_world - vec3(0.0, 0.0, step), time, scroll, tile, amplitude)) * inv_span;
    vec3 n = vec3(-gradient.x, 1.0, -gradient.y);
    return n * inversesqrt(dot(n, n));
}
