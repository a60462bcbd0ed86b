// Equivalent writing: the linear search steps incrementally, then the binary search halves a
// step (uv and height together) around the crossing instead of keeping two bounds.
vec2 relief_uv(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map) {
  vec2 ddx = dFdx(uv), ddy = dFdy(uv);
  float layers = floor(mix(32.0, 8.0, clamp(view_dir.z, 0.0, 1.0)));
  vec2 span = view_dir.xy / max(view_dir.z, 1e-3) * height_scale;
  vec2 delta = span / layers;
  float layer_height = 1.0 / layers;
  vec2 current = uv + span;
  float ray = 1.0;
  if (textureGrad(height_map, current, ddx, ddy).r >= ray) return current;
  for (float n = 0.0; n < layers; n += 1.0) {
    current -= delta;
    ray -= layer_height;
    if (textureGrad(height_map, current, ddx, ddy).r >= ray) break;
  }
  // [ray, ray + layer_height] holds the crossing; `current` stays at or under the relief.
  for (int i = 0; i < 6; ++i) {
    delta *= 0.5;
    layer_height *= 0.5;
    vec2 middle = current + delta;
    float middle_ray = ray + layer_height;
    if (textureGrad(height_map, middle, ddx, ddy).r >= middle_ray) {
      current = middle;
      ray = middle_ray;
    }
  }
  return current;
}
