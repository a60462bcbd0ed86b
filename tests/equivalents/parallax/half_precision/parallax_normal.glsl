// Exercise 4 for a mediump device: the normal read at the shifted uv is kept in a half-precision
// variable (IEEE half, 11 significant bits). The view direction goes to parallax_uv_limited as it
// came: rounded to half it would move the uv by up to ~3e-5, enough to change a normal read on a
// brick's bevel by 1e-2 (tests/equivalents/README.md). GLSL 3.30 has no packHalf2x16 (GLSL 4.20),
// so the rounding is written by hand: scale so the leading bit is bit 10, round, scale back.
// (Named per file: the exercise files are compiled together.)
vec3 mediump_pn(vec3 x) {
  vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
  return floor(x / e + 0.5) * e;
}

vec3 parallax_mapped_normal(sampler2D normal_map, sampler2D height_map, vec2 uv, vec3 view_dir,
                            float height_scale) {
  vec2 shifted_uv = parallax_uv_limited(uv, view_dir, height_scale, height_map);
  mediump vec3 n = mediump_pn(tangent_space_normal(normal_map, shifted_uv));
  return n;
}
