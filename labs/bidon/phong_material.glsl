// Glue helper (not an exercise): the Phong material every lighting function of the lab receives.
// The glue fills it from lab.toml [uniforms] (label_*, metal_*, rust_*) so an instructor can tune
// a material without touching code.
#include "phong_types.glsl"

PhongMaterial phong_material(vec3 albedo, float ambient, float diffuse, float specular,
                             float shininess, float metallic) {
  PhongMaterial material;
  material.albedo = albedo;
  material.ambient = ambient;
  material.diffuse = diffuse;
  material.specular = specular;
  material.shininess = shininess;
  material.metallic = metallic;
  return material;
}
