// Variant of exercise "caustics": the original lab text's caustics, which modulate the albedo
// (the colour) instead of the light: they also show in the ambient light, on the shadowed side.
// The report shows it beside the reference (caustics on the light).
// caustic_intensity: the caustic pattern C in [0, 1] at a world-space point. The pattern is cast
// from where the ray towards the light crosses the water plane, so the point is moved along the
// light direction up to the water line before sampling; the two frames from caustic_frame are
// blended. C fades in just below the water line and fades out with depth; it is 0 above the water.
// caustic_lighting: caustics are light, not paint: they scale the direct light only,
//   L = albedo * (ambient + irradiance * max(N.L, 0) * (1 + strength * C)).
const float CAUSTICS_TILES_PER_UNIT = 1.5;   // pattern repeats per world unit on the water plane
const float CAUSTICS_FADE_IN_DEPTH = 0.05;   // depth over which the caustics appear below the line
const float CAUSTICS_ABSORPTION = 0.8;       // exp(-absorption * depth) fade with depth

float caustic_intensity(sampler2DArray caustics, vec3 pos_world, vec3 light_dir, float water_level,
                        float time, float fps)
{
    float depth = water_level - pos_world.y;
    // Up to the water plane along the light direction; light_dir.y is guarded for a low light.
    float rise = max(depth, 0.0) / max(light_dir.y, 0.1);
    vec2 uv = (pos_world.xz + light_dir.xz * rise) * CAUSTICS_TILES_PER_UNIT;
    int layer0;
    int layer1;
    float weight = caustic_frame(time, fps, layer0, layer1);
    // No branch on depth: implicit derivatives must stay defined for the whole pixel quad.
    float c0 = texture(caustics, vec3(uv, float(layer0))).r;
    float c1 = texture(caustics, vec3(uv, float(layer1))).r;
    float fade = smoothstep(0.0, CAUSTICS_FADE_IN_DEPTH, depth) * exp(-CAUSTICS_ABSORPTION * max(depth, 0.0));
    return mix(c0, c1, weight) * fade;
}

vec3 caustic_lighting(vec3 albedo, vec3 ambient, vec3 irradiance, float n_dot_l, float caustic,
                      float strength)
{
    return albedo * (1.0 + strength * caustic) * (ambient + irradiance * max(n_dot_l, 0.0));
}
