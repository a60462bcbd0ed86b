// Glue helper (not an exercise): the Phong material every lighting function of the lab receives.
// The glue fills it from lab.toml [uniforms] (label_*, metal_*, rust_*) so an instructor can tune
// a material without touching code.
// Types only: lab.toml's shared_declarations puts this file at the top of every exercise's
// shader object, so the glue and the exercises agree on the struct.
struct PhongMaterial {
  vec3 albedo;      // the material's own colour at this fragment, linear RGB
  float ambient;    // k_a: ambient term = k_a * albedo
  float diffuse;    // k_d: diffuse term = k_d * albedo * max(N.L, 0) * light colour
  float specular;   // k_s: peak of the highlight
  float shininess;  // n: Phong exponent of (R.V)^n, > 0
  float metallic;   // highlight colour = mix(white, albedo, metallic): 0 dielectric, 1 metal
};
