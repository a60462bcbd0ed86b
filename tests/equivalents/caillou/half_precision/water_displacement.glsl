// Exercise "water_displacement" for a GLES device in mediump: the two heights read and the height
// are half-precision values (IEEE half, 11 significant bits); the position and the scrolling
// texture coordinates stay highp (the time reaches 1000 s).
// GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the
// leading bit is bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_wd(vec3 x)
{
    vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
    return floor(x / e + 0.5) * e;
}
float mediump_wd(float x) { return mediump_wd(vec3(x)).x; }

float water_height(sampler2D height_map, vec3 pos_world, float time, vec2 scroll, float tile, float amplitude)
{
    highp vec2 uv_a = pos_world.xz * tile + time * scroll;
    highp vec2 uv_b = pos_world.xz * (2.0 * tile) - time * scroll;   // twice finer, the other way
    float h_a = mediump_wd(textureLod(height_map, uv_a, 0.0).r);      // no derivatives in a vertex shader
    float h_b = mediump_wd(textureLod(height_map, uv_b, 0.0).r);
    return mediump_wd(amplitude * mediump_wd(h_a + 0.5 * h_b));
}

vec3 water_displace(vec3 pos_world, float height)
{
    return pos_world + vec3(0.0, height, 0.0);
}
