// Exercise "water" for a GLES device in mediump: the Fresnel term, the body colour, the highlight
// and the colour are half-precision values (IEEE half, 11 significant bits). The bases of the two
// powers stay highp: in half 1 - N·V and N·H move by steps of 2^-11, and x^5 and x^120 by 5 and
// 120 times that (tests/equivalents/README.md).
// GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the
// leading bit is bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_wa(vec3 x)
{
    vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
    return floor(x / e + 0.5) * e;
}
float mediump_wa(float x) { return mediump_wa(vec3(x)).x; }
const vec3 WATER_BODY_COLOR = vec3(0.015, 0.07, 0.08);
const vec3 WATER_SKY_COLOR = vec3(0.55, 0.68, 0.80);

vec4 water_color(vec3 normal, vec3 view_dir, vec3 light_dir, vec3 light_color)
{
    highp vec3 n = dot(normal, view_dir) < 0.0 ? -normal : normal;   // toward the viewer
    highp float grazing = 1.0 - max(dot(n, view_dir), 0.0);
    float fresnel = mediump_wa(0.02 + 0.98 * grazing * grazing * grazing * grazing * grazing);
    float diffuse = mediump_wa(0.35 + 0.65 * max(dot(normal, light_dir), 0.0));
    vec3 body = mediump_wa(WATER_BODY_COLOR * light_color * diffuse);
    vec3 rgb = mediump_wa(mix(body, WATER_SKY_COLOR, fresnel));
    if (dot(n, light_dir) >= 0.0) {
        highp vec3 h = normalize(light_dir + view_dir);
        float highlight = mediump_wa(pow(max(dot(n, h), 0.0), 120.0));
        rgb = mediump_wa(rgb + light_color * mediump_wa(0.8 * highlight));
    }
    return vec4(rgb, mediump_wa(mix(0.12, 0.9, fresnel)));
}
