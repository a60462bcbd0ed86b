// The normal as the cross product of the two tangents of the surface (x, H, z), spanned by the
// central differences: (2e, dHx, 0) and (0, dHz, 2e); cross(tz, tx) = 2e (-dHx, 2e, -dHz).
vec3 water_normal(sampler2D height_map, vec3 pos_world, float time, vec2 scroll, float tile, float amplitude,
                  float step)
{
    float east = water_height(height_map, pos_world + vec3(step, 0.0, 0.0), time, scroll, tile, amplitude);
    float west = water_height(height_map, pos_world - vec3(step, 0.0, 0.0), time, scroll, tile, amplitude);
    float north = water_height(height_map, pos_world + vec3(0.0, 0.0, step), time, scroll, tile, amplitude);
    float south = water_height(height_map, pos_world - vec3(0.0, 0.0, step), time, scroll, tile, amplitude);
    vec3 tangent_x = vec3(2.0 * step, east - west, 0.0);
    vec3 tangent_z = vec3(0.0, north - south, 2.0 * step);
    return normalize(cross(tangent_z, tangent_x));
}
