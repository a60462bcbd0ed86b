// texture() in place of textureLod (the height map has no mipmaps: a vertex shader's implicit
// level is 0, and in the fragment stage there is no other level to pick), the sum distributed.
float water_height(sampler2D height_map, vec3 pos_world, float time, vec2 scroll, float tile, float amplitude)
{
    vec2 base = tile * pos_world.xz;
    vec2 shift = scroll * time;
    return amplitude * texture(height_map, base + shift).r + (0.5 * amplitude) * texture(height_map, 2.0 * base - shift).r;
}

vec3 water_displace(vec3 pos_world, float height)
{
    vec3 p = pos_world;
    p.y += height;
    return p;
}
