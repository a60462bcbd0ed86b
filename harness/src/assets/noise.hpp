// Deterministic, periodic noise for generated textures. Everything here tiles on the unit square:
// lattice coordinates wrap modulo an integer period, so a texture sampled at u and u + 1 matches.
// Hand-written (no noise library in Debian's C++ set we use) and integer-hashed so results do not
// depend on std::hash or <random> distributions, which differ between standard libraries.
#pragma once
#include <cmath>
#include <cstdint>

namespace shadelab::assets_detail {

// A well-mixed 32-bit integer hash (Wellons' "lowbias32").
inline std::uint32_t hash_u32(std::uint32_t x) {
  x ^= x >> 16; x *= 0x7feb352dU;
  x ^= x >> 15; x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}
inline std::uint32_t hash_combine(std::uint32_t seed, std::uint32_t a, std::uint32_t b = 0, std::uint32_t c = 0) {
  std::uint32_t h = hash_u32(seed ^ 0x9e3779b9U);
  h = hash_u32(h ^ a);
  h = hash_u32((h + 0x632be59bU) ^ b);
  h = hash_u32((h + 0x85157af5U) ^ c);
  return h;
}
// [0, 1) from the top 24 bits (exact in float).
inline float unit_float(std::uint32_t h) { return float(h >> 8) * (1.0f / 16777216.0f); }

// Non-negative modulo for lattice wrapping.
inline int wrap_index(int i, int period) {
  int m = i % period;
  return m < 0 ? m + period : m;
}

inline float smoothstep(float edge0, float edge1, float x) {
  if (edge0 == edge1) return x < edge0 ? 0.0f : 1.0f;
  float t = (x - edge0) / (edge1 - edge0);
  t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
  return t * t * (3.0f - 2.0f * t);
}
inline float clamp01(float x) { return x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x); }
inline float mix(float a, float b, float t) { return a + (b - a) * t; }

// Periodic 2D gradient (Perlin) noise at lattice coordinates (x, y), period in lattice cells.
// Roughly in [-1, 1].
float periodic_perlin(float x, float y, int period, std::uint32_t seed);
// The same with separate periods along x and y (anisotropic features: streaks, grain).
float periodic_perlin2(float x, float y, int period_x, int period_y, std::uint32_t seed);

// Fractal sum of periodic Perlin noise over tile coordinates (u, v) (period 1 in both):
// octave k has integer frequency base_frequency * 2^k, so the sum stays periodic. Normalised by
// the sum of amplitudes: roughly in [-1, 1].
float periodic_fbm(float u, float v, int base_frequency, int octaves, float gain, std::uint32_t seed);
// fBm with integer base frequencies fu along u and fv along v (stretched features that still tile).
float periodic_fbm2(float u, float v, int fu, int fv, int octaves, float gain, std::uint32_t seed);

// Distances to the nearest and second nearest feature point of a periodic cellular (Worley)
// pattern with `cells` x `cells` cells over the tile; distances in cell units.
struct WorleyDistances {
  float f1 = 1e9f, f2 = 1e9f;
  std::uint32_t nearest_cell = 0;
};
// `feature(cx, cy, &px, &py)` gives the feature point of wrapped cell (cx, cy) inside the cell,
// in cell units [0,1); it must keep points inside their cell so a 3x3 search is exact enough.
template <class FeatureFn>
WorleyDistances periodic_worley(float u, float v, int cells, FeatureFn&& feature) {
  WorleyDistances out;
  float x = u * cells, y = v * cells;
  int ix = int(std::floor(x)), iy = int(std::floor(y));
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      int cx = ix + dx, cy = iy + dy;
      float px, py;
      feature(wrap_index(cx, cells), wrap_index(cy, cells), &px, &py);
      float ddx = float(cx) + px - x, ddy = float(cy) + py - y;
      float d = std::sqrt(ddx * ddx + ddy * ddy);
      if (d < out.f1) {
        out.f2 = out.f1;
        out.f1 = d;
        out.nearest_cell = std::uint32_t(wrap_index(cy, cells) * cells + wrap_index(cx, cells));
      } else if (d < out.f2) {
        out.f2 = d;
      }
    }
  }
  return out;
}

}  // namespace shadelab::assets_detail
