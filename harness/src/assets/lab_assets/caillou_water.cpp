// The caillou lab's water: the height map the water grid's vertex shader displaces by (GPU Gems
// 2, ch. 18: the mesh moved by a height texture fetched per vertex, scrolled with time), and the
// sandy river bed seen through it (clear water needs something to be seen through it).
#include <algorithm>
#include <cmath>
#include <vector>

#include "assets/lab_assets/lab_assets.hpp"
#include "assets/noise.hpp"
#include "assets/params.hpp"
#include "assets/textures_internal.hpp"

namespace shadelab::assets_detail {

using nlohmann::json;

namespace {

constexpr double two_pi = 6.283185307179586;

struct Wave {
  int kx = 0, ky = 0;    // whole cycles per tile along u and v: the sum tiles exactly
  double amplitude = 0;  // falls with the wavenumber: long swells, small ripples
  double phase = 0;
};

// A wind-driven sum of plane waves: wavenumbers spread between min and max cycles per tile,
// directions spread around the wind, amplitude ~ 1 / |k|^falloff. Deterministic (integer
// hashing); waves that round to the same wave vector add up, which changes nothing visible.
std::vector<Wave> waves_of(const json& p) {
  const int count = std::clamp(param_int(p, "waves"), 1, 256);
  const double k_min = std::max(1.0, param_number(p, "min_cycles"));
  const double k_max = std::max(k_min, param_number(p, "max_cycles"));
  const double wind = param_number(p, "wind_deg") * two_pi / 360.0;
  const double spread = param_number(p, "spread_deg") * two_pi / 360.0;
  const double falloff = param_number(p, "falloff");
  const std::uint32_t seed = seed_of(p);
  std::vector<Wave> out;
  for (int w = 0; w < count; ++w) {
    const std::uint32_t h = hash_combine(seed, std::uint32_t(w));
    const double magnitude = k_min * std::pow(k_max / k_min, double(unit_float(h)));
    const double angle = wind + spread * (2.0 * double(unit_float(hash_u32(h ^ 0x5bd1U))) - 1.0);
    Wave wave;
    wave.kx = int(std::lround(magnitude * std::cos(angle)));
    wave.ky = int(std::lround(magnitude * std::sin(angle)));
    if (wave.kx == 0 && wave.ky == 0) wave.kx = 1;
    wave.amplitude = std::pow(std::hypot(double(wave.kx), double(wave.ky)), -falloff);
    wave.phase = two_pi * double(unit_float(hash_u32(h ^ 0x9e37U)));
    out.push_back(wave);
  }
  return out;
}

// Height in [-1, 1] (the largest |h| over the tile is 1), zero mean: the water level stays put.
// `choppiness` sharpens the crests and flattens the troughs (h' = h + c (h^2 - mean h^2)), as
// wind waves do; 0 keeps the plain sum.
void generate_water_height(const json& p, int size, int, float* out) {
  const std::vector<Wave> waves = waves_of(p);
  const double choppiness = param_number(p, "choppiness");
  std::vector<double> h(std::size_t(size) * size, 0.0);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const double u = texel_centre(i, size), v = texel_centre(j, size);
      double sum = 0;
      for (const Wave& w : waves) sum += w.amplitude * std::sin(two_pi * (w.kx * u + w.ky * v) + w.phase);
      h[std::size_t(j) * size + i] = sum;
    }
  double mean_square = 0;
  for (double x : h) mean_square += x * x;
  mean_square /= double(h.size());
  for (double& x : h) x += choppiness * (x * x - mean_square) / std::sqrt(std::max(mean_square, 1e-30));
  double mean = 0;
  for (double x : h) mean += x;
  mean /= double(h.size());
  double peak = 0;
  for (double x : h) peak = std::max(peak, std::abs(x - mean));
  for (std::size_t t = 0; t < h.size(); ++t) out[t] = float((h[t] - mean) / std::max(peak, 1e-30));
}

// Sand with scattered gravel: fBm mottling of `sand`, fine grain, and two scales of periodic
// cellular gravel (a share `gravel` of the cells) shaded from `dark` to `light` by the cell's hash.
void generate_river_bed(const json& p, int size, int, float* out) {
  const auto sand = param_vec3(p, "sand");
  const auto dark = param_vec3(p, "dark");
  const auto light = param_vec3(p, "light");
  const int frequency = std::max(1, param_int(p, "frequency"));
  const int cells = std::max(1, param_int(p, "gravel_cells"));
  const float gravel = float(param_number(p, "gravel"));
  const std::uint32_t seed = seed_of(p);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const float u = texel_centre(i, size), v = texel_centre(j, size);
      const float mottle = 1.0f + 0.25f * periodic_fbm(u, v, frequency, 4, 0.5f, seed);
      const float grain = 1.0f + 0.18f * periodic_fbm(u, v, frequency * 32, 1, 0.5f, seed ^ 0x51dU);
      float rgb[3];
      for (int c = 0; c < 3; ++c) rgb[c] = sand[c] * mottle * grain;
      for (int scale = 0; scale < 2; ++scale) {
        const int n = cells << scale;
        const std::uint32_t layer_seed = seed ^ (0x6e1U + std::uint32_t(scale));
        auto point = [&](int cx, int cy, float* px, float* py) {
          const std::uint32_t h = hash_combine(layer_seed, std::uint32_t(cx), std::uint32_t(cy));
          *px = 0.25f + 0.5f * unit_float(h);
          *py = 0.25f + 0.5f * unit_float(hash_u32(h));
        };
        const WorleyDistances w = periodic_worley(u, v, n, point);
        const std::uint32_t h = hash_combine(layer_seed ^ 0xa11U, w.nearest_cell);
        if (unit_float(h) >= gravel) continue;
        const float radius = 0.15f + 0.3f * unit_float(hash_u32(h + 1));
        const float tone = unit_float(hash_u32(h + 2));
        // Rounded stones: darker at their rim, a soft edge into the sand.
        const float inside = 1.0f - smoothstep(0.75f * radius, radius, w.f1);
        const float shade = 0.75f + 0.25f * (1.0f - w.f1 / radius);
        for (int c = 0; c < 3; ++c) rgb[c] = mix(rgb[c], mix(dark[c], light[c], tone) * shade * grain, inside);
      }
      float* texel = out + (std::size_t(j) * size + i) * 3;
      for (int c = 0; c < 3; ++c) texel[c] = clamp01(rgb[c]);
    }
}

}  // namespace

void add_caillou_water_textures(TextureTable& table) {
  add_texture_generator(table, "water_height",
      json{{"waves", 40}, {"min_cycles", 2.0}, {"max_cycles", 14.0}, {"wind_deg", 15.0}, {"spread_deg", 55.0},
           {"falloff", 1.2}, {"choppiness", 0.25}, {"seed", 5}},
      1, 1, false,
      "Tileable water height in [-1, 1] (zero mean, largest |h| = 1; linear, store as r16f or r32f): a sum of `waves` "
      "plane waves of whole cycles per tile (min_cycles..max_cycles, log-uniform), directions wind_deg +- "
      "spread_deg, amplitude |k|^-falloff, hashed phases (seed); choppiness sharpens the crests.",
      generate_water_height);

  add_texture_generator(table, "river_bed",
      json{{"sand", {0.52, 0.45, 0.34}}, {"dark", {0.24, 0.21, 0.18}}, {"light", {0.6, 0.55, 0.47}}, {"frequency", 4},
           {"gravel_cells", 16}, {"gravel", 0.22}, {"seed", 17}},
      3, 1, true,
      "Sandy river bed (linear RGB, upload as sRGB): fBm mottling of `sand` at integer frequency, a fine grain, "
      "and gravel on two scales of periodic cells (gravel_cells, 2*gravel_cells; a share `gravel` of them), each "
      "stone between dark and light. Tiles.",
      generate_river_bed);
}

}  // namespace shadelab::assets_detail
