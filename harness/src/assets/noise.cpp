#include "assets/noise.hpp"

namespace shadelab::assets_detail {

namespace {

// Sixteen unit gradient directions: a table instead of per-lattice trigonometry.
struct GradientTable {
  float x[16], y[16];
  GradientTable() {
    for (int i = 0; i < 16; ++i) {
      double a = (i + 0.5) * 6.283185307179586 / 16.0;
      x[i] = float(std::cos(a));
      y[i] = float(std::sin(a));
    }
  }
};
const GradientTable gradients;

inline float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

inline float corner(int ix, int iy, int period_x, int period_y, std::uint32_t seed, float fx, float fy) {
  std::uint32_t h = hash_combine(seed, std::uint32_t(wrap_index(ix, period_x)), std::uint32_t(wrap_index(iy, period_y)));
  int g = int(h & 15U);
  return gradients.x[g] * fx + gradients.y[g] * fy;
}

}  // namespace

float periodic_perlin(float x, float y, int period, std::uint32_t seed) {
  return periodic_perlin2(x, y, period, period, seed);
}

float periodic_perlin2(float x, float y, int period_x, int period_y, std::uint32_t seed) {
  float fx0 = std::floor(x), fy0 = std::floor(y);
  int ix = int(fx0), iy = int(fy0);
  float fx = x - fx0, fy = y - fy0;
  float n00 = corner(ix, iy, period_x, period_y, seed, fx, fy);
  float n10 = corner(ix + 1, iy, period_x, period_y, seed, fx - 1.0f, fy);
  float n01 = corner(ix, iy + 1, period_x, period_y, seed, fx, fy - 1.0f);
  float n11 = corner(ix + 1, iy + 1, period_x, period_y, seed, fx - 1.0f, fy - 1.0f);
  float sx = fade(fx), sy = fade(fy);
  // 2D Perlin noise peaks near +-0.7; scale to about [-1, 1].
  return 1.41421356f * mix(mix(n00, n10, sx), mix(n01, n11, sx), sy);
}

float periodic_fbm(float u, float v, int base_frequency, int octaves, float gain, std::uint32_t seed) {
  float sum = 0.0f, amplitude = 1.0f, norm = 0.0f;
  int frequency = base_frequency < 1 ? 1 : base_frequency;
  for (int k = 0; k < octaves; ++k) {
    sum += amplitude * periodic_perlin(u * float(frequency), v * float(frequency), frequency,
                                       hash_u32(seed + 0x1000193U * std::uint32_t(k + 1)));
    norm += amplitude;
    amplitude *= gain;
    frequency *= 2;
  }
  return norm > 0.0f ? sum / norm : 0.0f;
}

float periodic_fbm2(float u, float v, int fu, int fv, int octaves, float gain, std::uint32_t seed) {
  float sum = 0.0f, amplitude = 1.0f, norm = 0.0f;
  int frequency_u = fu < 1 ? 1 : fu, frequency_v = fv < 1 ? 1 : fv;
  for (int k = 0; k < octaves; ++k) {
    sum += amplitude * periodic_perlin2(u * float(frequency_u), v * float(frequency_v), frequency_u, frequency_v,
                                        hash_u32(seed + 0x1000193U * std::uint32_t(k + 1)));
    norm += amplitude;
    amplitude *= gain;
    frequency_u *= 2;
    frequency_v *= 2;
  }
  return norm > 0.0f ? sum / norm : 0.0f;
}

}  // namespace shadelab::assets_detail
