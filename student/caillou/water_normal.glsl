// Exercise "water_normal" (normale de la surface par différences finies).
// The surface is y = H(x, z) with H = water_height(height_map, pos_world, time, scroll, tile, amplitude)
// (exercise 7: call it, with the same arguments). step: the finite-difference step, world units.
vec3 water_normal(sampler2D height_map, vec3 pos_world, float time, vec2 scroll, float tile, float amplitude,
                  float step)
{
    // TODO: central differences along x and along z:
    //   dH/dx = (H(x + step, z) - H(x - step, z)) / (2 step), dH/dz the same along z;
    //   return normalize(vec3(-dH/dx, 1, -dH/dz)) (world space, y up).
    // The default below is the normal of the flat plane.
    return vec3(0.0, 1.0, 0.0);
}
