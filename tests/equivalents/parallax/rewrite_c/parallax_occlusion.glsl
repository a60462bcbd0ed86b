// Equivalent writing (LearnOpenGL's "Parallax Occlusion Mapping", turned to this lab's heights):
// incremental steps, then the interpolation written with the distances after and before the hit.
vec2 parallax_uv_occlusion(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map) {
  vec2 ddx = dFdx(uv), ddy = dFdy(uv);
  float layers = floor(mix(32.0, 8.0, clamp(view_dir.z, 0.0, 1.0)));
  vec2 span = view_dir.xy / max(view_dir.z, 1e-3) * height_scale;
  vec2 delta = span / layers;
  float layer_height = 1.0 / layers;
  vec2 current = uv + span;
  float ray = 1.0;
  float h = textureGrad(height_map, current, ddx, ddy).r;
  if (h >= ray) return current;            // hit on the first sample: nothing before it
  float n = 0.0;
  for (; n < layers && h < ray; n += 1.0) {
    current -= delta;
    ray -= layer_height;
    h = textureGrad(height_map, current, ddx, ddy).r;
  }
  vec2 before = current + delta;
  float after_distance = h - ray;                     // >= 0: under the relief (or the last layer)
  float before_distance = textureGrad(height_map, before, ddx, ddy).r - (ray + layer_height);   // < 0
  float t = after_distance / (after_distance - before_distance);
  return current * (1.0 - t) + before * t;
}
