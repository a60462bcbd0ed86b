// Equivalent writing: the cone steps move the sample point incrementally along the ray
// (p -= span * step) instead of recomputing it from the ray's height, and there is no early
// exit near the surface (the binary search finds the same point).
vec2 cone_step_uv(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map, sampler2D cone_map) {
  vec2 ddx = dFdx(uv), ddy = dFdy(uv);
  vec2 span = view_dir.xy / max(view_dir.z, 1e-3) * height_scale;
  float run = length(span);
  vec2 p = uv + span;
  float ray = 1.0, last_above = 1.0;
  for (int i = 0; i < 15; ++i) {
    float h = textureGrad(height_map, p, ddx, ddy).r;
    if (h >= ray) break;
    last_above = ray;
    float cone = textureLod(cone_map, p, 0.0).r;
    float descent = cone * (ray - h) / max(run + cone, 1e-6);
    ray -= descent;
    p -= span * descent;
  }
  float low = ray, high = last_above;
  for (int i = 0; i < 8; ++i) {
    float mid = (low + high) * 0.5;
    if (textureGrad(height_map, uv + span * mid, ddx, ddy).r >= mid) low = mid;
    else high = mid;
  }
  return uv + span * low;
}
