// Exercise "triplanar_weights" for a GLES device in mediump: n², n⁴, their sum and the weights
// are half-precision values (IEEE half, 11 significant bits).
// GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the
// leading bit is bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_tw(vec3 x)
{
    vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
    return floor(x / e + 0.5) * e;
}
float mediump_tw(float x) { return mediump_tw(vec3(x)).x; }

vec3 triplanar_weights(vec3 n)
{
    vec3 w = mediump_tw(n * n);
    w = mediump_tw(w * w);                                    // |n|^4, no pow of a negative base
    float total = mediump_tw(w.x + w.y + w.z);
    return mediump_tw(w / max(total, 1e-4));                  // a zero normal gives 0, not NaN
}
