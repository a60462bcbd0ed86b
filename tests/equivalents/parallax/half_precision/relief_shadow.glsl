// Exercise 6c in mediump (IEEE half, 11 significant bits): the heights, the ray's heights, the
// depths, the occlusion and the shadow are half-precision values. The climb toward the light and
// the sample points stay highp: in half a sample would move by up to |climb| / 4096, which on a
// bevel changes the depth read (tests/equivalents/README.md). GLSL 3.30 has no packHalf2x16
// (GLSL 4.20), so the rounding is written by hand: scale so the leading bit is bit 10, round,
// scale back. (Named per file: the exercise files are compiled together.)
float mediump_sh(float x) {
  float e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
  return floor(x / e + 0.5) * e;
}

float relief_shadow(vec2 uv, vec2 uv_dx, vec2 uv_dy, vec3 light_dir, float height_scale, sampler2D height_map) {
  if (light_dir.z <= 0.0) return 1.0;                   // Lambert's term already darkens it
  float h0 = mediump_sh(textureGrad(height_map, uv, uv_dx, uv_dy).r);
  highp vec2 climb = light_dir.xy * (height_scale / max(light_dir.z, 1e-3));
  float occlusion = 0.0;
  for (int i = 1; i <= 16; ++i) {
    float t = float(i) / 16.0;                          // exact in half
    float ray_height = mediump_sh(mix(h0, 1.0, t));
    highp vec2 offset = climb * (ray_height - h0);
    float depth = mediump_sh(mediump_sh(textureGrad(height_map, uv + offset, uv_dx, uv_dy).r) - ray_height);
    occlusion = max(occlusion, mediump_sh(depth * (1.0 - t)));   // nearer samples weigh more
    if (occlusion >= 0.125) break;                      // fully shadowed already
  }
  return mediump_sh(clamp(1.0 - 8.0 * occlusion, 0.0, 1.0));
}
