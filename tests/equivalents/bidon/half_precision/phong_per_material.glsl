// Exercice 3 for a GLES device in mediump: each lit material and the blend are half-precision
// values (IEEE half, 11 significant bits). GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the
// rounding is written by hand: scale so the leading bit is bit 10, round, scale back. (Named per
// file: the exercise files are compiled together.)
vec3 mediump_pm(vec3 x) {
  vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
  return floor(x / e + 0.5) * e;
}

vec3 phong_per_material(vec3 normal, vec3 to_light, vec3 to_eye, vec3 light_color, vec3 weights,
                        PhongMaterial label, PhongMaterial metal, PhongMaterial rust) {
  vec3 w = mediump_pm(weights);
  vec3 lit = mediump_pm(w.x * mediump_pm(phong_lighting(normal, to_light, to_eye, light_color, label)));
  lit = mediump_pm(lit + w.y * mediump_pm(phong_lighting(normal, to_light, to_eye, light_color, metal)));
  return mediump_pm(lit + w.z * mediump_pm(phong_lighting(normal, to_light, to_eye, light_color, rust)));
}
