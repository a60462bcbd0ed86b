// The remap as one fused multiply-add per component, then an explicit inverse length.
vec3 tangent_space_normal(sampler2D normal_map, vec2 uv) {
  vec4 texel = texture(normal_map, uv);
  vec3 n = fma(texel.xyz, vec3(2.0), vec3(-1.0));
  return n * inversesqrt(dot(n, n));
}
