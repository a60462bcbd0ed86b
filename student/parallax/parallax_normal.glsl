// Exercise 4 — normal mapping combined with parallax.
// You may call tangent_space_normal (exercise 1) and parallax_uv_limited (exercise 3): they are
// declared for you and linked in (do not #include them here).
// TODO: shift uv with parallax_uv_limited(uv, view_dir, height_scale, height_map), then return
//       the normal read by tangent_space_normal(normal_map, ...) at the shifted uv, so the
//       lighting follows the displaced relief. (The glue reads the albedo at the same shifted uv.)
//       The default below is the geometric normal.
vec3 parallax_mapped_normal(sampler2D normal_map, sampler2D height_map, vec2 uv, vec3 view_dir,
                            float height_scale) {
  return vec3(0.0, 0.0, 1.0);
}
