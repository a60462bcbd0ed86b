// Exercise "water_normal" for a GLES device in mediump: the four heights, the slopes and the normal
// are half-precision values (IEEE half, 11 significant bits).
// GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the
// leading bit is bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_wn(vec3 x)
{
    vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
    return floor(x / e + 0.5) * e;
}
float mediump_wn(float x) { return mediump_wn(vec3(x)).x; }

vec3 water_normal(sampler2D height_map, vec3 pos_world, float time, vec2 scroll, float tile, float amplitude,
                  float step)
{
    vec3 dx = vec3(step, 0.0, 0.0);
    vec3 dz = vec3(0.0, 0.0, step);
    float east = mediump_wn(water_height(height_map, pos_world + dx, time, scroll, tile, amplitude));
    float west = mediump_wn(water_height(height_map, pos_world - dx, time, scroll, tile, amplitude));
    float north = mediump_wn(water_height(height_map, pos_world + dz, time, scroll, tile, amplitude));
    float south = mediump_wn(water_height(height_map, pos_world - dz, time, scroll, tile, amplitude));
    float slope_x = mediump_wn(mediump_wn(east - west) / (2.0 * step));   // central differences
    float slope_z = mediump_wn(mediump_wn(north - south) / (2.0 * step));
    return mediump_wn(normalize(vec3(-slope_x, 1.0, -slope_z)));
}
