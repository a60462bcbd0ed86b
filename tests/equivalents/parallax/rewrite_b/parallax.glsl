// tan(theta) times the unit horizontal direction instead of xy / z; the guard on view_dir.z only
// acts below cos = 1e-4 (89.994 degrees), beyond the probe's 89.9.
vec2 parallax_uv(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map) {
  float lift = height_scale * texture(height_map, uv).r;
  vec2 toward_eye = view_dir.xy / max(view_dir.z, 1e-4);
  return fma(toward_eye, vec2(lift), uv);
}
