// Exercise "water_displacement" (déplacement de la surface par une texture, dans le vertex shader).
// This file is compiled into the VERTEX shader (water.vert): no derivatives here, so sample the
// height map at an explicit level: textureLod(height_map, uv, 0.0).r (a height in [-1, 1], tiling).
// pos_world: the vertex on the flat plane (world space, y up: the map is sampled at its x and z);
// time: seconds; scroll: tiles per second; tile: tiles per world unit; amplitude: world units.
float water_height(sampler2D height_map, vec3 pos_world, float time, vec2 scroll, float tile, float amplitude)
{
    // TODO: two layers of the same map that scroll across each other:
    //   uv_a = pos.xz * tile + time * scroll
    //   uv_b = pos.xz * (2 * tile) - time * scroll
    //   return amplitude * (h(uv_a) + 0.5 * h(uv_b))
    // The default below is the flat plane.
    return 0.0;
}

vec3 water_displace(vec3 pos_world, float height)
{
    // TODO: move the point up (world +y) by the height.
    return pos_world;
}
