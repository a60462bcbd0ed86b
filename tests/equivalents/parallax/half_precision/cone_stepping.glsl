// Exercise 6b in mediump (IEEE half, 11 significant bits): the heights and cone ratios read and
// the steps are half-precision values. The ray (span, its height, the sample points) stays highp:
// in half, a sample would move by up to |span| / 4096 (0.17 texel at 85°, height scale 0.12),
// which at a bevel changes where the ray stops (tests/equivalents/README.md).
// GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the
// leading bit is bit 10, round, scale back. (Named per file: the files are compiled together.)
vec3 mediump_cs(vec3 x) {
  vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
  return floor(x / e + 0.5) * e;
}
float mediump_cs(float x) { return mediump_cs(vec3(x)).x; }

vec2 cone_step_uv(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map, sampler2D cone_map) {
  vec2 uv_dx = dFdx(uv);
  vec2 uv_dy = dFdy(uv);
  highp vec2 span = view_dir.xy * (height_scale / max(view_dir.z, 1e-3));
  float run = mediump_cs(length(span));

  highp float ray_height = 1.0;
  highp float above = 1.0;
  for (int i = 0; i < 15; ++i) {
    vec2 p = uv + span * ray_height;
    float h = mediump_cs(textureGrad(height_map, p, uv_dx, uv_dy).r);
    if (h >= ray_height) break;
    if (ray_height - h < 1e-4) return p;    // on the relief already: nothing left to refine
    above = ray_height;
    float ratio = mediump_cs(textureLod(cone_map, p, 0.0).r);
    float advance = mediump_cs(ratio * mediump_cs(ray_height - h) / max(mediump_cs(run + ratio), 1e-6));
    ray_height -= advance;
  }
  highp float below = ray_height;
  for (int i = 0; i < 8; ++i) {
    highp float middle = 0.5 * (above + below);
    float h = mediump_cs(textureGrad(height_map, uv + span * middle, uv_dx, uv_dy).r);
    if (h >= middle) below = middle;
    else above = middle;
  }
  return uv + span * below;
}
