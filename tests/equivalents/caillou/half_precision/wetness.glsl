// Exercise "wetness" for a GLES device in mediump: the wetness, the albedo, the specular, the
// shininess and the normal are half-precision values (IEEE half, 11 significant bits).
// GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the
// leading bit is bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_we(vec3 x)
{
    vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
    return floor(x / e + 0.5) * e;
}
float mediump_we(float x) { return mediump_we(vec3(x)).x; }
const float WETNESS_PI = 3.14159265358979;

float wetness_amount(float height_above_water, float wet_band)
{
    float x = mediump_we(clamp(height_above_water / max(wet_band, 1e-4), 0.0, 1.0));
    return mediump_we(0.5 + 0.5 * cos(WETNESS_PI * x));   // 1 at the water line, 0 at the band's top
}

void apply_wetness(float height_above_water, float wet_band, vec3 geometric_normal,
                   inout vec3 albedo, inout vec3 normal, inout float specular, inout float shininess)
{
    float wet = wetness_amount(height_above_water, wet_band);
    albedo = mediump_we(albedo * mediump_we(1.0 - 0.6 * wet));       // darker: water fills the pores
    specular = mediump_we(mix(specular, 0.5, wet));                  // shinier
    shininess = mediump_we(shininess * mediump_we(1.0 + 7.0 * wet)); // sharper: up to 8x
    normal = mediump_we(normalize(mix(normal, geometric_normal, wet)));  // smoother
}
