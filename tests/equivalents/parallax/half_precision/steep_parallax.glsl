// Exercise 5a for a mediump device: only the offset it returns is a half-precision value (IEEE
// half, 11 significant bits). The march stays highp: its answer jumps a whole layer when a
// comparison flips, and in half a height just under the brick tops (h = 1) rounds to 1 and stops
// the ray at its first sample; the layer count from a half cos(theta) flips too (measured in
// tests/equivalents/README.md). GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is
// written by hand: scale so the leading bit is bit 10, round, scale back. (Named per file: the
// exercise files are compiled together.)
vec2 mediump_sp(vec2 x) {
  vec2 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
  return floor(x / e + 0.5) * e;
}

vec2 parallax_uv_steep(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map) {
  highp vec2 uv_dx = dFdx(uv);
  highp vec2 uv_dy = dFdy(uv);
  highp vec2 span = view_dir.xy * (height_scale / max(view_dir.z, 1e-3));
  int layer_count = int(mix(32.0, 8.0, clamp(view_dir.z, 0.0, 1.0)));
  highp float layer_step = 1.0 / float(layer_count);

  highp float ray_height = 1.0;
  for (int k = 0; k < 32; ++k) {               // the last layer (height 0) always qualifies
    if (k >= layer_count || textureGrad(height_map, uv + span * ray_height, uv_dx, uv_dy).r >= ray_height) break;
    ray_height -= layer_step;
  }
  return uv + mediump_sp(span * max(ray_height, 0.0));
}
