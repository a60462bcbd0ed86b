// Exercise "water_displacement" (déplacement de la surface par une texture, dans le vertex shader).
// Compiled into the vertex shader (water.vert): the water grid's vertices are moved by a height
// map fetched per vertex (GPU Gems 2, ch. 18). The height map h(uv) in [-1, 1] tiles (repeat wrap)
// and is sampled twice, as two scrolling layers that cross:
//   layer a: uv_a = pos.xz * tile + time * scroll              (tile: tiles per world unit, scroll: tiles per second)
//   layer b: uv_b = pos.xz * (2 * tile) - time * scroll        (twice finer, running the other way)
//   height = amplitude * (h(uv_a) + 0.5 * h(uv_b))         (world units)
// water_displace moves a world-space point along the world's up axis (+y) by the height.
// A vertex shader has no derivatives: sample at an explicit level (textureLod, level 0).
float water_height(sampler2D height_map, vec3 pos_world, float time, vec2 scroll, float tile, float amplitude)
{
    vec2 uv_a = pos_world.xz + time * scroll;
    vec2 uv_b = pos_world.xz * 2.0 - time * scroll;
    float h = textureLod(height_map, uv_a, 0.0).r + 0.5 * textureLod(height_map, uv_b, 0.0).r;
    return amplitude * h;
}

vec3 water_displace(vec3 pos_world, float height)
{
    return pos_world + vec3(0.0, height, 0.0);
}
