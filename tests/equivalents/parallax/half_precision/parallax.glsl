// Exercise 2 in mediump (IEEE half, 11 significant bits): the height, the view direction and the
// offset are half-precision values; uv stays highp (a texture coordinate needs its 24 bits).
// GLSL 3.30 has no packHalf2x16, so the rounding is written by hand: scale so the leading bit is
// bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_px(vec3 x) {
  vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
  return floor(x / e + 0.5) * e;
}

vec2 parallax_uv(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map) {
  float h = mediump_px(vec3(texture(height_map, uv).r)).x;
  vec3 v = mediump_px(view_dir);
  float lift = mediump_px(vec3(height_scale * h)).x;
  float along = mediump_px(vec3(lift / v.z)).x;          // height_scale * h * tan(theta) / sin(theta)
  vec2 offset = mediump_px(vec3(v.xy * along, 0.0)).xy;
  return uv + offset;
}
