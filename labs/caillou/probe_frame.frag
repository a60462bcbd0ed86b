#version 330 core
// Probe of caustic_frame: each pixel evaluates one (time, fps) and writes the blend the scene
// would show, with frame k standing for the point (cos, sin)(2 pi k / 32) and a layer outside
// 0..31 clamped as the texture array clamps it: rg = (1 - w) F(layer0) + w F(layer1). The blend
// is continuous in time (no jump where a frame ends), so rounding differences cost ~1e-5 while a
// wrong frame, weight, loop or fps costs up to a whole frame (|F(k+1) - F(k)| = 0.196).
// Fixed view (probe_seed = 0): time 0..400 s along x (past one loop of 32 * fps s for fps < 12.5:
// a loop length written 32 * fps shows), fps 4..40 along y. Random views (a seed per
// view, [random_views] seeds): both drawn per pixel from the same ranges.
layout(location = 0) out vec4 frag_color;
uniform vec2 u_resolution;
uniform float probe_seed;

#include "caustic_frame.glsl"

// pcg3d (Jarzynski & Olano, "Hash Functions for GPU Rendering", 2020): integer arithmetic only,
// so the same seed gives the same inputs on every renderer.
uvec3 probe_hash(uvec3 v) {
    v = v * 1664525u + 1013904223u;
    v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
    v ^= v >> 16u;
    v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
    return v;
}

vec2 frame_point(int layer) {
    float a = 6.2831853 * float(clamp(layer, 0, 31)) / 32.0;
    return vec2(cos(a), sin(a));
}

void main()
{
    vec2 cell = (floor(gl_FragCoord.xy) + 0.5) / u_resolution;
    if (probe_seed > 0.0)
        cell = (vec3(probe_hash(uvec3(uvec2(gl_FragCoord.xy), uint(probe_seed)))) / 4294967295.0).xy;
    float time = 400.0 * cell.x;
    float fps = mix(4.0, 40.0, cell.y);
    int layer0 = 0, layer1 = 0;
    float weight = caustic_frame(time, fps, layer0, layer1);
    frag_color = vec4(mix(frame_point(layer0), frame_point(layer1), weight), 0.0, 1.0);
}
