// Exercise "triplanar_projection" for a GLES device in mediump: the three samples and the blend
// are half-precision values (IEEE half, 11 significant bits); the projected coordinates stay highp.
// GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the
// leading bit is bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_tp(vec3 x)
{
    vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
    return floor(x / e + 0.5) * e;
}
float mediump_tp(float x) { return mediump_tp(vec3(x)).x; }

vec3 triplanar_color(sampler2D tex, vec3 pos_object, vec3 weights, float scale)
{
    highp vec3 p = pos_object * scale;
    vec3 along_x = mediump_tp(texture(tex, p.zy).rgb);
    vec3 along_y = mediump_tp(texture(tex, p.xz).rgb);
    vec3 along_z = mediump_tp(texture(tex, p.xy).rgb);
    vec3 w = mediump_tp(weights);
    return mediump_tp(mediump_tp(mediump_tp(w.x * along_x) + w.y * along_y) + w.z * along_z);
}
