// Exercice 1 for a GLES device in mediump: the weights, the three colours and the blend are
// half-precision values (IEEE half, 11 significant bits); the uv stays highp. GLSL 3.30 has no
// packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the leading bit is bit
// 10, round, scale back. (Named per file: the exercise files are compiled together.)
vec3 mediump_ba(vec3 x) {
  vec3 e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
  return floor(x / e + 0.5) * e;
}

vec3 blend_albedo(vec2 uv, sampler2D decal, sampler2D metal, sampler2D rust, sampler2D blend_map) {
  vec3 w = mediump_ba(texture(blend_map, uv).rgb);
  vec3 label = mediump_ba(texture(decal, vec2(0.65 - uv.x, uv.y)).rgb);   // the label, mirrored
  vec3 brushed = mediump_ba(texture(metal, uv).rgb);
  vec3 rusty = mediump_ba(texture(rust, uv).rgb);
  vec3 color = mediump_ba(w.r * label);
  color = mediump_ba(color + w.g * brushed);
  return mediump_ba(color + w.b * rusty);
}
