// Exercice 2 for a GLES device in mediump: N·L, the material terms and the lit colour are
// half-precision values (IEEE half, 11 significant bits). The highlight's base R·V stays highp:
// in half it moves by steps of 2^-11 near 1, and (R·V)^n by up to n * 2^-12 of its peak (10 % at
// the metal's n = 400: bands on a device, and 4x over the probe's 0.01; tests/equivalents/README.md).
// GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the
// leading bit is bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_pl(vec3 x) {
  vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
  return floor(x / e + 0.5) * e;
}
float mediump_pl(float x) { return mediump_pl(vec3(x)).x; }

vec3 phong_lighting(vec3 normal, vec3 to_light, vec3 to_eye, vec3 light_color,
                    PhongMaterial material) {
  highp vec3 n = normalize(normal);
  highp vec3 l = normalize(to_light);
  highp vec3 v = normalize(to_eye);
  float n_dot_l = mediump_pl(dot(n, l));
  vec3 albedo = mediump_pl(material.albedo);

  vec3 lit = mediump_pl(material.ambient * albedo);
  vec3 direct = mediump_pl(material.diffuse * albedo * max(n_dot_l, 0.0));
  if (dot(n, l) > 0.0) {                       // no highlight from a light behind the surface
    highp vec3 r = 2.0 * dot(n, l) * n - l;    // reflect(-l, n)
    float highlight = mediump_pl(pow(max(dot(r, v), 0.0), material.shininess));
    vec3 tint = mediump_pl(mix(vec3(1.0), albedo, material.metallic));
    direct = mediump_pl(direct + material.specular * tint * highlight);
  }
  return mediump_pl(lit + mediump_pl(light_color * direct));
}
