// Exercise 1, written for a GLES device where the shader runs in mediump (IEEE half: 11
// significant bits). GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding a mediump
// register does is written by hand: scale so the leading bit is bit 10, round, scale back.
// (Named per file: the exercise files are compiled together.)
vec3 mediump_nm(vec3 x) {
  vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
  return floor(x / e + 0.5) * e;
}

vec3 tangent_space_normal(sampler2D normal_map, vec2 uv) {
  vec3 n = mediump_nm(texture(normal_map, uv).rgb * 2.0 - 1.0);
  float len = mediump_nm(vec3(length(n))).x;
  return mediump_nm(n / len);
}
