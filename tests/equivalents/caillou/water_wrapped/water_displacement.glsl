// The scroll wrapped to one tile before it is added (fract: the map repeats, so a whole number of
// tiles changes nothing), which keeps the texture coordinates small at large times.
float water_height(sampler2D height_map, vec3 pos_world, float time, vec2 scroll, float tile, float amplitude)
{
    vec2 shift = fract(time * scroll);
    float layer_a = textureLod(height_map, pos_world.xz * tile + shift, 0.0).r;
    float layer_b = textureLod(height_map, pos_world.xz * (2.0 * tile) + (1.0 - shift), 0.0).r;
    return amplitude * (layer_a + 0.5 * layer_b);
}

vec3 water_displace(vec3 pos_world, float height)
{
    return vec3(pos_world.x, pos_world.y + height, pos_world.z);
}
