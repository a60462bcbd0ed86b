// Exercise 5b in mediump (IEEE half, 11 significant bits): the span, the layer heights, the gaps,
// the weight and the offset are half-precision values; uv and its derivatives stay highp. GLSL
// 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the leading
// bit is bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_pom(vec3 x) {
  vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
  return floor(x / e + 0.5) * e;
}
float mediump_pom(float x) { return mediump_pom(vec3(x)).x; }
vec2 mediump_pom(vec2 x) { return mediump_pom(vec3(x, 0.0)).xy; }

vec2 parallax_uv_occlusion(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map) {
  vec2 uv_dx = dFdx(uv);
  vec2 uv_dy = dFdy(uv);
  vec3 v = mediump_pom(view_dir);
  vec2 span = mediump_pom(v.xy * mediump_pom(height_scale / max(v.z, 1e-3)));
  int layer_count = int(mix(32.0, 8.0, clamp(v.z, 0.0, 1.0)));
  float layer_step = mediump_pom(1.0 / float(layer_count));

  vec2 offset = span;
  float gap = 0.0;
  vec2 previous_offset = offset;
  float previous_gap = 0.0;
  for (int k = 0; k <= 32; ++k) {
    previous_offset = offset;
    previous_gap = gap;
    float ray_height = mediump_pom(1.0 - float(k) * layer_step);
    offset = mediump_pom(span * ray_height);
    gap = mediump_pom(mediump_pom(textureGrad(height_map, uv + offset, uv_dx, uv_dy).r) - ray_height);
    if (k >= layer_count || gap >= 0.0) {
      if (k == 0) return uv + offset;          // a hit on the first sample: nothing before it
      float weight = mediump_pom(gap / mediump_pom(gap - previous_gap));
      return uv + mediump_pom(mix(offset, previous_offset, weight));
    }
  }
  return uv + offset;
}
