// The caillou lab's textures: the pebble's granite albedo and the looping caustic frames.
#include <cmath>
#include <vector>

#include "assets/lab_assets/caustics.hpp"
#include "assets/lab_assets/lab_assets.hpp"
#include "assets/noise.hpp"
#include "assets/params.hpp"
#include "assets/textures_internal.hpp"

namespace shadelab {

namespace assets_detail {

using nlohmann::json;

namespace {

constexpr double two_pi = 6.283185307179586;

// One layer of granite grains: a share `speckle` of periodic cells holds a grain whose mineral
// (dark, light, feldspar) and radius come from the cell's hash. Returns the mineral's blend weight.
float grain_layer(float u, float v, int cells, float speckle, std::uint32_t seed, int* mineral) {
  auto point = [&](int cx, int cy, float* px, float* py) {
    std::uint32_t h = hash_combine(seed, cx, cy);
    *px = 0.2f + 0.6f * unit_float(h);
    *py = 0.2f + 0.6f * unit_float(hash_u32(h));
  };
  WorleyDistances w = periodic_worley(u, v, cells, point);
  std::uint32_t h = hash_combine(seed ^ 0x6a7U, w.nearest_cell);
  if (unit_float(h) >= speckle) return 0.0f;
  float pick = unit_float(hash_u32(h));
  *mineral = pick < 0.5f ? 0 : (pick < 0.8f ? 1 : 2);
  float radius = 0.25f + 0.4f * unit_float(hash_u32(h + 1));
  return 1.0f - smoothstep(0.7f * radius, radius, w.f1);
}

// Feature points of one caustic Worley layer at conceptual frame k, computed once per frame
// (cells^2 points) instead of once per texel and neighbour.
struct CausticLayer {
  int cells = 1;
  std::vector<float> x, y;
};

CausticLayer caustic_layer(const json& p, int layer, std::int64_t frame) {
  CausticLayer out;
  out.cells = std::max(1, param_int(p, "cells")) << layer;
  std::int64_t cycles = param_int(p, "cycles");
  float orbit = std::min(0.2f, std::max(0.0f, float(param_number(p, "orbit"))));
  std::uint32_t layer_seed = hash_u32(seed_of(p) + 0x51f15eU * std::uint32_t(layer + 1));
  out.x.resize(std::size_t(out.cells) * out.cells);
  out.y.resize(out.x.size());
  for (int cy = 0; cy < out.cells; ++cy)
    for (int cx = 0; cx < out.cells; ++cx) {
      std::uint32_t h = hash_combine(layer_seed, cx, cy);
      // Integer turns per loop (+-1 or +-2 times cycles); the phase step is an integer modulo 32,
      // so frame k and k + 32 produce identical angles, not merely close ones.
      std::int64_t turns = cycles * ((h & 1U) ? 1 : 2) * ((h & 2U) ? 1 : -1);
      std::int64_t step = (turns * frame) % caustics_frame_count;
      if (step < 0) step += caustics_frame_count;
      double angle = two_pi * (double(step) / caustics_frame_count + double(unit_float(hash_u32(h ^ 0xa5U))));
      float radius = orbit * (0.5f + 0.5f * unit_float(hash_u32(h ^ 0x3cU)));
      // Centres in [0.3, 0.7] plus an orbit of at most 0.2 keep each point inside its cell.
      std::size_t index = std::size_t(cy) * out.cells + cx;
      out.x[index] = 0.3f + 0.4f * unit_float(hash_u32(h ^ 0x1U)) + radius * float(std::cos(angle));
      out.y[index] = 0.3f + 0.4f * unit_float(hash_u32(h ^ 0x2U)) + radius * float(std::sin(angle));
    }
  return out;
}

// Ridged F2 - F1 of two moving Worley layers: bright thin lines along the cell borders.
void fill_caustic_frame(const json& p, int size, std::int64_t frame, float* out) {
  float intensity = float(param_number(p, "intensity"));
  float sharpness = float(param_number(p, "sharpness"));
  const float weights[2] = {0.65f, 0.35f};
  CausticLayer layers[2] = {caustic_layer(p, 0, frame), caustic_layer(p, 1, frame)};
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      float u = texel_centre(i, size), v = texel_centre(j, size), total = 0.0f;
      for (int l = 0; l < 2; ++l) {
        const CausticLayer& layer = layers[l];
        auto point = [&](int cx, int cy, float* px, float* py) {
          std::size_t index = std::size_t(cy) * layer.cells + cx;
          *px = layer.x[index];
          *py = layer.y[index];
        };
        WorleyDistances w = periodic_worley(u, v, layer.cells, point);
        total += weights[l] * std::pow(1.0f - clamp01(w.f2 - w.f1), sharpness);
      }
      out[std::size_t(j) * size + i] = clamp01(intensity * total);
    }
}

// A river pebble: a rock worn smooth, grey-brown, with fine grain, faint sedimentary bands and a
// few thin quartz veins. Every term is periodic on the tile (integer frequencies and directions),
// so the triplanar projection repeats it without seams.
void generate_pebble_albedo(const json& p, int size, int, float* out) {
  auto grey = param_vec3(p, "base");
  auto brown = param_vec3(p, "brown");
  auto vein_color = param_vec3(p, "vein");
  auto dark = param_vec3(p, "dark");
  int frequency = std::max(1, param_int(p, "frequency"));
  float mottle = float(param_number(p, "mottle"));
  float grain = float(param_number(p, "grain"));
  float bands = float(param_number(p, "bands"));
  int veins = std::max(0, std::min(8, param_int(p, "veins")));
  float vein_width = float(param_number(p, "vein_width"));
  int cells = std::max(1, param_int(p, "speckle_cells"));
  float speckle = float(param_number(p, "speckle"));
  std::uint32_t seed = seed_of(p);
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      float u = texel_centre(i, size), v = texel_centre(j, size);
      // Two tones, mottled at the pebble's scale.
      float tone = clamp01(0.5f + 0.9f * periodic_fbm(u, v, frequency, 4, 0.5f, seed));
      float rgb[3];
      for (int c = 0; c < 3; ++c) rgb[c] = mix(grey[c], brown[c], tone);
      // Sedimentary layering: soft bands along an integer direction (3, 1), warped.
      float warp = periodic_fbm(u, v, frequency, 3, 0.5f, seed ^ 0xba9dU);
      float layer = std::sin(2.0f * 3.14159265f * (3.0f * u + 1.0f * v + 0.6f * warp));
      float shade = 1.0f + bands * layer + mottle * periodic_fbm(u, v, 4 * frequency, 3, 0.5f, seed ^ 0x3077U);
      // Fine grain: high-frequency noise and texel-level sand, low in contrast.
      shade *= 1.0f + grain * (0.7f * periodic_fbm(u, v, 32 * frequency, 2, 0.5f, seed ^ 0x6a1U) +
                               0.6f * (unit_float(hash_combine(seed ^ 0x5a4dU, std::uint32_t(i), std::uint32_t(j))) - 0.5f));
      for (int c = 0; c < 3; ++c) rgb[c] *= shade;
      // Tiny dark mineral grains, few and small (a pebble, not terrazzo).
      int mineral = 0;
      float speck = grain_layer(u, v, cells, speckle, seed ^ 0x9a1U, &mineral);
      for (int c = 0; c < 3; ++c) rgb[c] = mix(rgb[c], mineral == 1 ? vein_color[c] : dark[c], 0.45f * speck);
      // Quartz veins: thin light lines across the stone along integer directions (so they tile),
      // meandering a little, fading in and out along their length.
      static const int directions[4][2] = {{1, 2}, {2, -1}, {1, -3}, {3, 1}};
      for (int k = 0; k < veins; ++k) {
        const int* d = directions[k % 4];
        float x = float(d[0]) * u + float(d[1]) * v + 0.37f * float(k) +
                  0.12f * periodic_fbm(u, v, 2, 3, 0.5f, seed ^ (0x7e1bU + 977U * std::uint32_t(k)));
        float distance = std::fabs(x - std::floor(x) - 0.5f) / std::sqrt(float(d[0] * d[0] + d[1] * d[1]));
        float presence = smoothstep(0.35f, 0.6f, 0.5f + 0.5f * periodic_fbm(u, v, 2, 2, 0.5f, seed ^ (0x1d7U + std::uint32_t(k))));
        float vein = presence * (1.0f - smoothstep(0.4f * vein_width, vein_width, distance));
        for (int c = 0; c < 3; ++c) rgb[c] = mix(rgb[c], vein_color[c], 0.75f * vein);
      }
      float* texel = out + (std::size_t(j) * size + i) * 3;
      for (int c = 0; c < 3; ++c) texel[c] = clamp01(rgb[c]);
    }
  }
}

void generate_caustics(const json& p, int size, int layer, float* out) { fill_caustic_frame(p, size, layer, out); }

}  // namespace

void add_caillou_textures(TextureTable& table) {
  add_texture_generator(table, "pebble_albedo",
      json{{"base", {0.21, 0.205, 0.19}},
           {"brown", {0.25, 0.2, 0.15}},
           {"vein", {0.56, 0.54, 0.5}},
           {"dark", {0.06, 0.058, 0.055}},
           {"frequency", 3},
           {"mottle", 0.12},
           {"grain", 0.16},
           {"bands", 0.06},
           {"veins", 2},
           {"vein_width", 0.004},
           {"speckle_cells", 128},
           {"speckle", 0.08},
           {"seed", 7}},
      3, 1, true,
      "River pebble albedo (linear RGB, upload as sRGB): base (grey) and brown tones mixed by fBm at integer "
      "frequency, `mottle` of finer fBm, faint sedimentary `bands` along the direction (3, 1), fine `grain` "
      "(fBm at 32x the frequency plus per-texel sand), a share `speckle` of speckle_cells^2 cells holding a tiny "
      "dark (or light) grain, and `veins` (up to 8) thin quartz veins of colour vein along integer directions, "
      "meandering and fading in and out (vein_width in uv); seed. Tiles (for triplanar projection).",
      generate_pebble_albedo, 2);

  add_texture_generator(table, "caustics",
      json{{"cells", 5}, {"cycles", 1}, {"orbit", 0.18}, {"sharpness", 7.0}, {"intensity", 1.0}, {"seed", 11}},
      1, caustics_frame_count, false,
      "32 looping caustic frames (texture array): two periodic Worley layers (cells and 2*cells per tile) "
      "whose points orbit (radius `orbit` in cells) an integer number of times (cycles * {1,2}) per 32 frames; "
      "value intensity * (1 - (F2 - F1))^sharpness. Tiles in space, frame 32 = frame 0; only requested layers "
      "are generated.",
      generate_caustics);
}

}  // namespace assets_detail

std::vector<float> caustics_frame(int size, const nlohmann::json& params, std::int64_t k) {
  nlohmann::json canonical = assets_detail::canonical_texture_params("caustics", params);
  std::vector<float> frame(std::size_t(size) * size, 0.0f);
  assets_detail::fill_caustic_frame(canonical, size, k, frame.data());
  return frame;
}

}  // namespace shadelab
