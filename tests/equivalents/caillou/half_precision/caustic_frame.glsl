// Exercise "caustic_frame" for a GLES device in mediump: the frame position in the loop and the
// blend weight are half-precision values (IEEE half, 11 significant bits). The time stays highp:
// at 400 s a half time is up to 0.125 s off, two frames at 16 fps (tests/equivalents/README.md).
// GLSL 3.30 has no packHalf2x16 (GLSL 4.20), so the rounding is written by hand: scale so the
// leading bit is bit 10, round, scale back. (Named per file: the exercise files are compiled together.)
float mediump_cf(float x)
{
    float e = exp2(max(floor(log2(max(abs(x), 1e-30))), -14.0) - 10.0);
    return floor(x / e + 0.5) * e;
}

float caustic_frame(float time, float fps, out int layer0, out int layer1)
{
    highp float seconds_in_loop = mod(time, 32.0 / fps);     // one loop is 32 frames
    float f = mediump_cf(seconds_in_loop * fps);
    float frame = floor(f);
    layer0 = int(frame) % 32;                                 // f may round up to 32 itself
    layer1 = (layer0 + 1) % 32;
    return mediump_cf(f - frame);
}
