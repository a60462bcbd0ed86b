// Exercise 6a in mediump (IEEE half, 11 significant bits): the span, the ray heights, the heights
// read and the offset are half-precision values; uv and its derivatives stay highp. GLSL 3.30 has
// no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the leading bit is
// bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_rm(vec3 x) {
  vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
  return floor(x / e + 0.5) * e;
}
float mediump_rm(float x) { return mediump_rm(vec3(x)).x; }
vec2 mediump_rm(vec2 x) { return mediump_rm(vec3(x, 0.0)).xy; }

vec2 relief_uv(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map) {
  vec2 uv_dx = dFdx(uv);
  vec2 uv_dy = dFdy(uv);
  vec3 v = mediump_rm(view_dir);
  vec2 span = mediump_rm(v.xy * mediump_rm(height_scale / max(v.z, 1e-3)));
  int layer_count = int(mix(32.0, 8.0, clamp(v.z, 0.0, 1.0)));
  float layer_step = mediump_rm(1.0 / float(layer_count));

  int hit = layer_count;
  for (int k = 0; k <= 32; ++k) {
    float ray_height = mediump_rm(1.0 - float(k) * layer_step);
    float h = mediump_rm(textureGrad(height_map, uv + mediump_rm(span * ray_height), uv_dx, uv_dy).r);
    if (k >= layer_count || h >= ray_height) {
      hit = k;
      break;
    }
  }
  if (hit == 0) return uv + span;
  float below = mediump_rm(1.0 - float(hit) * layer_step);
  float above = mediump_rm(below + layer_step);
  for (int i = 0; i < 6; ++i) {
    float middle = mediump_rm(0.5 * (above + below));
    float h = mediump_rm(textureGrad(height_map, uv + mediump_rm(span * middle), uv_dx, uv_dy).r);
    if (h >= middle) below = middle;
    else above = middle;
  }
  return uv + mediump_rm(span * below);
}
