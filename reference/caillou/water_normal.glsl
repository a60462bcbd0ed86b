// Exercise "water_normal" (normale de la surface par différences finies).
// The normal of the displaced surface y = H(x, z) (H = water_height, the same arguments), from
// central differences of step `step` (world units) along x and z:
//   dH/dx = (H(x + step, z) - H(x - step, z)) / (2 step),   dH/dz likewise,
//   normal = normalize(vec3(-dH/dx, 1, -dH/dz))            (world space, y up, unit length)
vec3 water_normal(sampler2D height_map, vec3 pos_world, float time, vec2 scroll, float tile, float amplitude,
                  float step)
{
    vec3 dx = vec3(step, 0.0, 0.0);
    vec3 dz = vec3(0.0, 0.0, step);
    float slope_x = (water_height(height_map, pos_world + dx, time, scroll, tile, amplitude)
                   - water_height(height_map, pos_world - dx, time, scroll, tile, amplitude)) / (2.0 * step);
    float slope_z = (water_height(height_map, pos_world + dz, time, scroll, tile, amplitude)
                   - water_height(height_map, pos_world - dz, time, scroll, tile, amplitude)) / (2.0 * step);
    return normalize(vec3(-slope_x, 1.0, -slope_z));
}
