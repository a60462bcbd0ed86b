// Equivalent writing (LearnOpenGL's "Parallax Mapping" loop, turned to this lab's heights): the
// sample point and the ray's height are stepped incrementally (uv -= delta, height -= step)
// instead of recomputed from k, so their rounding differs from the reference's; a ray that grazes
// a flat top at the very height of a layer may stop one layer apart.
vec2 parallax_uv_steep(vec2 uv, vec3 view_dir, float height_scale, sampler2D height_map) {
  vec2 ddx = dFdx(uv), ddy = dFdy(uv);
  float layers = floor(mix(32.0, 8.0, clamp(view_dir.z, 0.0, 1.0)));
  vec2 span = view_dir.xy / max(view_dir.z, 1e-3) * height_scale;
  vec2 delta = span / layers;
  float layer_height = 1.0 / layers;
  vec2 current = uv + span;
  float ray = 1.0;
  float h = textureGrad(height_map, current, ddx, ddy).r;
  for (float n = 0.0; n < layers && h < ray; n += 1.0) {
    current -= delta;
    ray -= layer_height;
    h = textureGrad(height_map, current, ddx, ddy).r;
  }
  return current;
}
