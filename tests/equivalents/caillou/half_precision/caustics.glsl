// Exercise "caustics" for a GLES device in mediump: the depth, the rise to the water, the two
// frames read, the fade, the intensity and the lit colour are half-precision values (IEEE half, 11
// significant bits); the caustics texture coordinate stays highp.
// GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the
// leading bit is bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_cs(vec3 x)
{
    vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
    return floor(x / e + 0.5) * e;
}
float mediump_cs(float x) { return mediump_cs(vec3(x)).x; }
const float CAUSTICS_TILES_PER_UNIT = 1.5;
const float CAUSTICS_FADE_IN_DEPTH = 0.05;
const float CAUSTICS_ABSORPTION = 0.8;

float caustic_intensity(sampler2DArray caustics, vec3 pos_world, vec3 light_dir, float water_level,
                        float time, float fps)
{
    float depth = mediump_cs(water_level - pos_world.y);
    float rise = mediump_cs(max(depth, 0.0) / max(light_dir.y, 0.1));   // up to the water plane
    highp vec2 uv = (pos_world.xz + light_dir.xz * rise) * CAUSTICS_TILES_PER_UNIT;
    int layer0;
    int layer1;
    float weight = caustic_frame(time, fps, layer0, layer1);
    float c0 = mediump_cs(texture(caustics, vec3(uv, float(layer0))).r);
    float c1 = mediump_cs(texture(caustics, vec3(uv, float(layer1))).r);
    float fade = mediump_cs(smoothstep(0.0, CAUSTICS_FADE_IN_DEPTH, depth) * exp(-CAUSTICS_ABSORPTION * max(depth, 0.0)));
    return mediump_cs(mediump_cs(mix(c0, c1, weight)) * fade);
}

vec3 caustic_lighting(vec3 albedo, vec3 ambient, vec3 irradiance, float n_dot_l, float caustic,
                      float strength)
{
    float boost = mediump_cs(1.0 + strength * caustic);          // caustics scale the direct light only
    vec3 light = mediump_cs(ambient + mediump_cs(irradiance * max(n_dot_l, 0.0)) * boost);
    return mediump_cs(albedo * light);
}
