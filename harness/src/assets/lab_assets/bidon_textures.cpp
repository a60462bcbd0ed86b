// The bidon lab's can textures: label decal, brushed metal, rust and the blend map of their weights.
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "assets/noise.hpp"
#include "assets/params.hpp"
#include "assets/lab_assets/lab_assets.hpp"
#include "assets/textures_internal.hpp"

namespace shadelab::assets_detail {

using nlohmann::json;

namespace {

constexpr float pi = 3.14159265358979f;

// A 5 x 7 bitmap font (rows from the top, '1' = ink): the label's brand, tagline and figures are
// real letters, so the label reads like one and shows at once when it is mirrored or upside down.
struct Glyph {
  char c;
  const char* rows;
};
constexpr Glyph font[] = {
    {'A', "01110100011000111111100011000110001"}, {'B', "11110100011000111110100011000111110"},
    {'C', "01110100011000010000100001000101110"}, {'D', "11110100011000110001100011000111110"},
    {'E', "11111100001000011110100001000011111"}, {'F', "11111100001000011110100001000010000"},
    {'G', "01110100011000010111100011000101111"}, {'H', "10001100011000111111100011000110001"},
    {'I', "01110001000010000100001000010001110"}, {'J', "00111000100001000010000101001001100"},
    {'K', "10001100101010011000101001001010001"}, {'L', "10000100001000010000100001000011111"},
    {'M', "10001110111010110101100011000110001"}, {'N', "10001100011100110101100111000110001"},
    {'O', "01110100011000110001100011000101110"}, {'P', "11110100011000111110100001000010000"},
    {'Q', "01110100011000110001101011001001101"}, {'R', "11110100011000111110101001001010001"},
    {'S', "01111100001000001110000010000111110"}, {'T', "11111001000010000100001000010000100"},
    {'U', "10001100011000110001100011000101110"}, {'V', "10001100011000110001100010101000100"},
    {'W', "10001100011000110101101011010101010"}, {'X', "10001100010101000100010101000110001"},
    {'Y', "10001100010101000100001000010000100"}, {'Z', "11111000010001000100010001000011111"},
    {'0', "01110100011001110101110011000101110"}, {'1', "00100011000010000100001000010001110"},
    {'2', "01110100010000100010001000100011111"}, {'3', "11111000100010000010000011000101110"},
    {'4', "00010001100101010010111110001000010"}, {'5', "11111100001111000001000011000101110"},
    {'6', "00110010001000011110100011000101110"}, {'7', "11111000010001000100010000100001000"},
    {'8', "01110100011000101110100011000101110"}, {'9', "01110100011000101111000010001001100"},
};

const char* glyph_rows(char c) {
  for (const Glyph& glyph : font)
    if (glyph.c == c) return glyph.rows;
  return nullptr;  // a space, or a character the font lacks: no ink
}

// Ink of `text` at (x, y): letters 7 units high (unit = height / 7) from (x0, y0) (bottom left),
// one unit of space between letters. All in the label's square units.
bool text_ink(const std::string& text, float x, float y, float x0, float y0, float height) {
  float unit = height / 7.0f;
  if (y < y0 || y >= y0 + height || x < x0 || x >= x0 + 6.0f * unit * float(text.size())) return false;
  int column = int(std::floor((x - x0) / unit)), row = 6 - int(std::floor((y - y0) / unit));
  int letter = column / 6, cell = column % 6;
  if (cell == 5 || row < 0 || row > 6) return false;
  const char* rows = glyph_rows(text[std::size_t(letter)]);
  return rows && rows[row * 5 + cell] == '1';
}

// Blur along u with a wrapped box of 2r+1 texels (running sum).
void box_blur_rows(std::vector<float>& values, int size, int radius) {
  std::vector<float> row(size);
  double inv = 1.0 / double(2 * radius + 1);
  for (int j = 0; j < size; ++j) {
    float* line = values.data() + std::size_t(j) * size;
    std::copy(line, line + size, row.begin());
    double sum = 0.0;
    for (int k = -radius; k <= radius; ++k) sum += row[wrap_index(k, size)];
    for (int i = 0; i < size; ++i) {
      line[i] = float(sum * inv);
      sum += row[wrap_index(i + radius + 1, size)] - row[wrap_index(i - radius, size)];
    }
  }
}

// The label's elements, in label units: x across the label (0..1), y up it (0..aspect, so units
// are square on the can). Returns the colour index: 0 paper, 1 brand, 2 accent, 3 ink, 4 white.
struct LabelLayout {
  float aspect;
  std::string brand, tagline, volume;
  std::uint32_t seed;
};

int label_element(const LabelLayout& L, float x, float y) {
  const float A = L.aspect;
  // Rounded corners: outside the rounded rectangle is the can's paper (the map's patch is
  // rounded the same way).
  const float round = 0.06f;
  float cx = std::max(std::fabs(x - 0.5f) - (0.5f - round), 0.0f), cy = std::max(std::fabs(y - 0.5f * A) - (0.5f * A - round), 0.0f);
  float outside = std::sqrt(cx * cx + cy * cy) - round;
  if (outside > 0.0f) return 0;
  if (outside > -0.014f) return 1;  // thin frame in the brand colour
  // The brand band at the top, the brand in white letters on it.
  float band_low = 0.71f * A, band_high = 0.93f * A;
  if (y >= band_low && y < band_high) {
    float height = 0.62f * (band_high - band_low);
    if (text_ink(L.brand, x, y, 0.08f, band_low + 0.19f * (band_high - band_low), height)) return 4;
    return 1;
  }
  // A wave of the accent colour under the band.
  float wave = 0.665f * A + 0.016f * std::sin(2.0f * pi * (1.3f * x + 0.1f));
  if (std::fabs(y - wave) < 0.013f) return 2;
  // The logo: a brand-coloured ring around an accent disc holding a white drop (point up).
  float lx = x - 0.24f, ly = y - 0.43f * A, lr = std::sqrt(lx * lx + ly * ly);
  const float logo = 0.15f;
  if (lr < logo) {
    if (lr > logo - 0.022f) return 1;
    float drop_r = 0.055f, dy = ly + 0.03f;
    bool drop = dy <= 0.0f ? lx * lx + dy * dy < drop_r * drop_r : std::fabs(lx) < drop_r * (1.0f - dy / 0.13f) && dy < 0.13f;
    if (drop) {
      float hx = lx + 0.022f, hy = dy + 0.012f;  // a small shine on the drop's left
      return hx * hx + hy * hy < 0.012f * 0.012f ? 2 : 4;
    }
    return 2;
  }
  // Tagline in letters, then lines of "text" (word blocks, ragged right) beside the logo.
  const float text_x = 0.45f;
  if (text_ink(L.tagline, x, y, text_x, 0.52f * A, 0.07f)) return 3;
  for (int line = 0; line < 4; ++line) {
    float base = (0.445f - 0.062f * float(line)) * A;
    if (y < base || y >= base + 0.022f) continue;
    std::uint32_t h = hash_combine(L.seed, 0x7e47U, std::uint32_t(line));
    float end = text_x + (line == 3 ? 0.22f : 0.36f + 0.12f * unit_float(h));
    float word_start = text_x;
    for (int word = 0; word < 12 && word_start < end; ++word) {
      float length = 0.035f + 0.075f * unit_float(hash_u32(h + std::uint32_t(word)));
      float word_end = std::min(word_start + length, end);
      if (x >= word_start && x < word_end) return 3;
      word_start = word_end + 0.016f;
    }
  }
  // A stripe above the foot of the label; the volume in big figures; a barcode in a white box.
  if (y >= 0.2f * A && y < 0.225f * A && x > 0.05f && x < 0.95f) return 2;
  if (text_ink(L.volume, x, y, 0.07f, 0.04f * A, 0.11f * A)) return 1;
  const float bx0 = 0.6f, bx1 = 0.93f, by0 = 0.035f * A, by1 = 0.165f * A;
  if (x >= bx0 && x < bx1 && y >= by0 && y < by1) {
    const int modules = 23;
    float inner0 = bx0 + 0.02f, module = (bx1 - bx0 - 0.04f) / float(modules);
    int m = int(std::floor((x - inner0) / module));
    if (m < 0 || m >= modules || y < by0 + 0.012f || y > by1 - 0.012f) return 4;
    // Guard bars at both ends (101) and hashed modules between.
    bool bar = (m == 0 || m == 2 || m == modules - 1 || m == modules - 3) ||
               (m > 2 && m < modules - 3 && (hash_combine(L.seed, 0xba7U, std::uint32_t(m)) & 1U));
    return bar ? 3 : 4;
  }
  return 0;
}

// The rest of the wrap (never on the label patch of a correct render): four back panels of small
// print, each its own, so a decal read at a wrong offset shows text that names the offset.
int back_element(const LabelLayout& L, int panel, float x, float y) {
  const float A = L.aspect;
  if (x < 0.06f || x > 0.94f || y < 0.08f * A || y > 0.92f * A) return 0;
  std::uint32_t h = hash_combine(L.seed, 0xbac7U, std::uint32_t(panel));
  if (y > 0.82f * A) return x < 0.3f + 0.5f * unit_float(h) ? 1 : 0;  // a heading bar of the brand colour
  // Paragraphs of word blocks: 13 lines, a blank line after a hashed few.
  int line = int(std::floor((0.8f * A - y) / (0.055f * A)));
  if (line < 0 || line > 12 || (0.8f * A - y) - 0.055f * A * float(line) > 0.026f * A) return 0;
  std::uint32_t lh = hash_combine(h, std::uint32_t(line));
  if (unit_float(lh) < 0.15f) return 0;
  float end = 0.06f + 0.88f * (unit_float(hash_u32(lh)) < 0.25f ? 0.3f + 0.4f * unit_float(hash_u32(lh + 1)) : 1.0f);
  float start = 0.06f;
  for (int word = 0; word < 16 && start < end; ++word) {
    float length = 0.03f + 0.09f * unit_float(hash_u32(lh + 7 + std::uint32_t(word)));
    float stop = std::min(start + length, end);
    if (x >= start && x < stop) return 3;
    start = stop + 0.02f;
  }
  return 0;
}

void generate_label_decal(const json& p, int size, int, float* out) {
  ParamVec<3> palette[5] = {param_vec3(p, "background"), param_vec3(p, "brand_color"), param_vec3(p, "accent_color"),
                            param_vec3(p, "ink_color"), param_vec3(p, "white")};
  auto band = p.at("band");
  float v0 = band[0].get<float>(), v1 = band[1].get<float>();
  float width = float(param_number(p, "width"));
  LabelLayout layout{float(param_number(p, "aspect")), p.at("brand").get<std::string>(), p.at("tagline").get<std::string>(),
                     p.at("volume").get<std::string>(), seed_of(p)};
  int samples = std::max(1, std::min(16, param_int(p, "supersample")));
  float u0 = 0.5f - 0.5f * width;
  const int back_panels = 4;
  float back_width = (1.0f - width) / float(back_panels);
  auto shade = [&](float u, float v) -> const float* {
    float y = (v - v0) / (v1 - v0);
    if (y < 0.0f || y >= 1.0f || !(v1 > v0)) return palette[0].v;
    float x = (u - u0) / width;
    if (x >= 0.0f && x < 1.0f) return palette[label_element(layout, x, y * layout.aspect)].v;
    // The back panels fill the rest of [0, 1) in u from the front panel's right edge, so the decal tiles.
    float back = u - (u0 + width);
    back -= std::floor(back);
    int panel = std::min(back_panels - 1, int(back / back_width));
    return palette[back_element(layout, panel, back / back_width - float(panel), y * layout.aspect)].v;  // ~square: the panels are nearly as wide
  };
  // Box-filtered supersampling inside the label (crisp edges, at most one texel of transition);
  // the paper around it is one colour.
  for (int j = 0; j < size; ++j) {
    float vj = texel_centre(j, size);
    bool row_in = vj + 1.0f / float(size) > v0 && vj - 1.0f / float(size) < v1;
    for (int i = 0; i < size; ++i) {
      float ui = texel_centre(i, size);
      bool front = ui + 1.0f / float(size) > u0 && ui - 1.0f / float(size) < u0 + width;
      int n = row_in ? (front ? samples : std::min(samples, 2)) : 1;  // the small print needs less
      float rgb[3] = {0, 0, 0}, weight = 1.0f / float(n * n);
      for (int sy = 0; sy < n; ++sy)
        for (int sx = 0; sx < n; ++sx) {
          const float* c = n == 1 ? palette[0].v
                                  : shade((float(i) + (float(sx) + 0.5f) / float(n)) / float(size),
                                          (float(j) + (float(sy) + 0.5f) / float(n)) / float(size));
          for (int k = 0; k < 3; ++k) rgb[k] += c[k] * weight;
        }
      float* texel = out + (std::size_t(j) * size + i) * 3;
      for (int k = 0; k < 3; ++k) texel[k] = clamp01(rgb[k]);
    }
  }
}
void generate_brushed_metal(const json& p, int size, int, float* out) {
  auto tint = param_vec3(p, "tint");
  float contrast = float(param_number(p, "contrast"));
  std::uint32_t seed = seed_of(p);
  std::vector<float> values(std::size_t(size) * size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) values[std::size_t(j) * size + i] = unit_float(hash_combine(seed, i, j));
  // Three box passes approximate a Gaussian streak (central limit) at linear cost.
  int radius = int(std::lround(0.5 * param_number(p, "streak") * size / 3.0));
  radius = std::max(1, std::min(radius, (size - 1) / 2));
  if (size >= 3)
    for (int pass = 0; pass < 3; ++pass) box_blur_rows(values, size, radius);
  // Standardise: the blur shrinks the variance by the streak length, contrast should not depend on it.
  double mean = 0.0, square = 0.0;
  for (float x : values) { mean += x; square += double(x) * x; }
  mean /= double(values.size());
  double deviation = std::sqrt(std::max(1e-12, square / double(values.size()) - mean * mean));
  for (std::size_t t = 0; t < values.size(); ++t) {
    float z = float((values[t] - mean) / deviation);
    for (int c = 0; c < 3; ++c) out[t * 3 + c] = clamp01(tint[c] * (1.0f + contrast * z));
  }
}

void generate_rust(const json& p, int size, int, float* out) {
  int frequency = std::max(1, param_int(p, "frequency"));
  int octaves = std::max(1, std::min(10, param_int(p, "octaves")));
  float warp = float(param_number(p, "warp"));
  float grain = float(param_number(p, "grain"));
  float streaks = float(param_number(p, "streaks"));
  float flakes = float(param_number(p, "flakes"));
  float pits = float(param_number(p, "pits"));
  int pit_cells = std::max(1, param_int(p, "pit_cells"));
  ParamVec<3> ramp[4] = {param_vec3(p, "dark"), param_vec3(p, "mid"), param_vec3(p, "light"), param_vec3(p, "ochre")};
  std::uint32_t seed = seed_of(p);
  auto pit_point = [&](int cx, int cy, float* px, float* py) {
    std::uint32_t h = hash_combine(seed ^ 0x917U, cx, cy);
    *px = 0.25f + 0.5f * unit_float(h);
    *py = 0.25f + 0.5f * unit_float(hash_u32(h));
  };
  const int flake_cells = std::max(2, frequency * 3);
  auto flake_point = [&](int cx, int cy, float* px, float* py) {
    std::uint32_t h = hash_combine(seed ^ 0xf1a4eU, cx, cy);
    *px = 0.15f + 0.7f * unit_float(h);
    *py = 0.15f + 0.7f * unit_float(hash_u32(h));
  };
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      float u = texel_centre(i, size), v = texel_centre(j, size);
      // The warp is itself periodic, so u + warp(u, v) stays on the same torus: the result tiles.
      float wu = warp * periodic_fbm(u, v, frequency, 3, 0.5f, seed ^ 0x11U);
      float wv = warp * periodic_fbm(u, v, frequency, 3, 0.5f, seed ^ 0x22U);
      float t = 0.5f + 0.5f * periodic_fbm(u + wu, v + wv, frequency, octaves, 0.6f, seed ^ 0x33U);
      // Fine granular oxide, and runs washed down the can (noise stretched along v).
      t += grain * periodic_fbm(u, v, 16 * frequency, 2, 0.5f, seed ^ 0x66U);
      t += streaks * periodic_fbm2(u + wu, v, 8 * frequency, 2 * frequency, 2, 0.5f, seed ^ 0x44U);
      t = clamp01((t - 0.2f) / 0.6f);
      // Ramp: black-brown -> brown -> orange -> ochre.
      float x = 3.0f * t;
      int k = std::min(2, int(x));
      float rgb[3];
      for (int c = 0; c < 3; ++c) rgb[c] = mix(ramp[k][c], ramp[k + 1][c], smoothstep(0.0f, 1.0f, x - float(k)));
      // Scale: oxide flakes, each its own tone, with dark cracks between some of them.
      WorleyDistances f = periodic_worley(u + wu, v + wv, flake_cells, flake_point);
      std::uint32_t flake = hash_combine(seed ^ 0x1f7U, f.nearest_cell);
      float lift = 0.8f + 0.4f * unit_float(flake);
      float crack = unit_float(hash_u32(flake)) < 0.6f ? flakes * (1.0f - smoothstep(0.0f, 0.06f, f.f2 - f.f1)) : 0.0f;
      for (int c = 0; c < 3; ++c) rgb[c] = mix(rgb[c] * lift, ramp[0][c] * 0.5f, crack);
      // Pits: small dark holes, in clusters (only where a coarse field is high).
      float cluster = smoothstep(0.5f, 0.7f, 0.5f + 0.5f * periodic_fbm(u, v, frequency, 2, 0.5f, seed ^ 0x55U));
      WorleyDistances w = periodic_worley(u, v, pit_cells, pit_point);
      std::uint32_t cell = hash_combine(seed ^ 0x9177U, w.nearest_cell);
      if (unit_float(cell) < pits * cluster) {
        float radius = 0.12f + 0.18f * unit_float(hash_u32(cell));
        float hole = 1.0f - smoothstep(0.4f * radius, radius, w.f1);
        for (int c = 0; c < 3; ++c) rgb[c] = mix(rgb[c], ramp[0][c] * 0.3f, hole * 0.9f);
      }
      float* texel = out + (std::size_t(j) * size + i) * 3;
      for (int c = 0; c < 3; ++c) texel[c] = clamp01(rgb[c]);
    }
  }
}

// Rust of the can, in the map's (u, v): what the weights see. Built on a float field by
// splatting features (streaks, pits) into their bounding boxes, so the cost is their area.
struct CanLayout {
  float label_u0, label_u1, label_v0, label_v1, label_round, softness;
  float wall_top, rim;
  float edges[4];
  float handle[4];
};

// Adds a streak of rust running down from (u, v_top): width in u, length in v, fading downward,
// wobbling slightly; wrapped in u.
void splat_streak(std::vector<float>& field, int size, float u, float v_top, float width, float length, float strength,
                  std::uint32_t seed) {
  int j0 = std::max(0, int(std::floor((v_top - length) * size))), j1 = std::min(size - 1, int(std::ceil(v_top * size)));
  int half = int(std::ceil(2.5f * width * size)) + 2;
  int centre = int(std::floor(u * size));
  for (int j = j0; j <= j1; ++j) {
    float v = texel_centre(j, size), down = (v_top - v) / length;
    if (down < 0.0f || down > 1.0f) continue;
    // Fades out downward, starts with a short bright head, wobbles with v.
    float fade = std::pow(1.0f - down, 1.4f) * (0.75f + 0.25f * smoothstep(0.0f, 0.05f, down));
    float wobble = 0.35f * width * periodic_perlin(u * 7.0f, v * 24.0f, 24, seed);
    float w = width * (0.6f + 0.4f * (1.0f - down));
    for (int i = centre - half; i <= centre + half; ++i) {
      float du = (texel_centre(i, size) - u - wobble) / w;
      float value = strength * fade * std::exp(-du * du);
      float& cell = field[std::size_t(j) * size + wrap_index(i, size)];
      cell = std::max(cell, value);
    }
  }
}

void splat_pit(std::vector<float>& field, int size, float u, float v, float radius, float drip) {
  int r = int(std::ceil(radius * size)) + 1;
  int ci = int(std::floor(u * size)), cj = int(std::floor(v * size));
  for (int j = std::max(0, cj - r); j <= std::min(size - 1, cj + r); ++j)
    for (int i = ci - r; i <= ci + r; ++i) {
      float du = texel_centre(i, size) - u, dv = texel_centre(j, size) - v;
      float value = 1.0f - smoothstep(0.6f * radius, radius, std::sqrt(du * du + dv * dv));
      float& cell = field[std::size_t(j) * size + wrap_index(i, size)];
      cell = std::max(cell, value);
    }
  if (drip > 0.0f) splat_streak(field, size, u, v, 0.45f * radius, drip, 0.9f, std::uint32_t(u * 1e6f));
}

void generate_blend_map(const json& p, int size, int, float* out) {
  auto vec2 = [&](const char* key) { return std::pair<float, float>(p.at(key)[0].get<float>(), p.at(key)[1].get<float>()); };
  CanLayout can{};
  std::tie(can.label_u0, can.label_u1) = vec2("label_u");
  std::tie(can.label_v0, can.label_v1) = vec2("label_band");
  can.label_round = float(param_number(p, "label_round"));
  can.softness = float(param_number(p, "band_softness"));
  can.wall_top = float(param_number(p, "wall_top"));
  can.rim = float(param_number(p, "rim"));
  for (int k = 0; k < 4; ++k) can.edges[k] = p.at("edges_u")[k].get<float>();
  for (int k = 0; k < 4; ++k) can.handle[k] = p.at("handle_u")[k].get<float>();
  float amount = float(param_number(p, "rust_amount"));
  int streak_count = std::max(0, param_int(p, "streaks"));
  int cluster_count = std::max(0, param_int(p, "pit_clusters"));
  int frequency = std::max(1, param_int(p, "rust_frequency"));
  std::uint32_t seed = seed_of(p);
  std::vector<float> field(std::size_t(size) * size, 0.0f);

  // Streaks run down from where water sits and runs off: the top of the wall (under the
  // shoulder), most of them under the handle's legs and down the four rounded edges.
  for (int k = 0; k < streak_count; ++k) {
    std::uint32_t h = hash_combine(seed, 0x57eaU, std::uint32_t(k));
    float pick = unit_float(h), jitter = unit_float(hash_u32(h)) - 0.5f;
    float u;
    if (pick < 0.3f) u = can.edges[k % 4] + 0.02f * jitter;
    else if (pick < 0.55f) u = can.handle[k % 4] + 0.015f * jitter;
    else u = unit_float(hash_u32(h + 1));
    u -= std::floor(u);
    float top = can.wall_top + 0.01f * (unit_float(hash_u32(h + 2)) - 0.5f);
    float length = amount * (0.06f + 0.32f * std::pow(unit_float(hash_u32(h + 3)), 1.5f));
    float width = 0.003f + 0.007f * unit_float(hash_u32(h + 4));
    // Mostly faint stains (the paint shows through), a few heavy runs.
    float strength = 0.55f + 0.7f * std::pow(unit_float(hash_u32(h + 5)), 1.5f);
    splat_streak(field, size, u, top, width, length, strength, hash_u32(h + 6));
  }
  // Pits come in clusters (a scratch, a dent), the lower ones dripping a short streak.
  for (int c = 0; c < cluster_count; ++c) {
    std::uint32_t h = hash_combine(seed, 0xc1U, std::uint32_t(c));
    float cu = unit_float(h), cv = can.rim + (can.wall_top - can.rim) * unit_float(hash_u32(h));
    int pits = 6 + int(10.0f * unit_float(hash_u32(h + 1)));
    for (int k = 0; k < pits; ++k) {
      std::uint32_t q = hash_combine(h, std::uint32_t(k));
      float du = 0.03f * (unit_float(q) - 0.5f) + 0.02f * (unit_float(hash_u32(q + 9)) - 0.5f);
      float dv = 0.04f * (unit_float(hash_u32(q)) - 0.5f);
      float radius = 0.0025f + 0.0055f * unit_float(hash_u32(q + 1));
      float drip = unit_float(hash_u32(q + 2)) < 0.4f ? 0.02f + 0.06f * unit_float(hash_u32(q + 3)) : 0.0f;
      float pu = cu + du;
      splat_pit(field, size, pu - std::floor(pu), cv + dv, radius, drip);
    }
  }

  for (int j = 0; j < size; ++j) {
    float v = texel_centre(j, size);
    for (int i = 0; i < size; ++i) {
      float u = texel_centre(i, size);
      float noise = 0.5f + 0.5f * periodic_fbm(u, v, frequency, 5, 0.55f, seed ^ 0x3aU);
      // The foot of the can rusts from the bottom up, raggedly.
      float ragged = periodic_fbm(u, v, 2 * frequency, 3, 0.6f, seed ^ 0x4bU);
      float rim = 1.0f - smoothstep(can.rim - 0.015f, can.rim + 0.015f, v - 0.09f * ragged - 0.05f * (noise - 0.5f));
      // Paint wears off along the rounded edges, more low on the can.
      float edge = 0.0f;
      for (float e : can.edges) {
        float d = std::fabs(u - e);
        d = std::min(d, 1.0f - d);
        edge = std::max(edge, std::exp(-d * d / (0.012f * 0.012f)));
      }
      edge *= smoothstep(0.45f, 0.75f, noise + 0.35f * (1.0f - v / std::max(1e-3f, can.wall_top)));
      if (v > can.wall_top) edge = 0.0f;
      // The shoulder's rounded edge, just above the wall, loses its paint in patches too.
      float above = (v - can.wall_top) / 0.04f;
      float shoulder = above > 0.0f && above < 1.0f ? std::sin(3.14159265f * above) : 0.0f;
      shoulder *= smoothstep(0.58f, 0.72f, noise);
      float rust_field = std::max({rim, edge, shoulder, field[std::size_t(j) * size + i]});
      // Breaks the streaks' and pits' edges up a little: rust is never a clean shape.
      float rust = smoothstep(0.1f, 0.55f, rust_field * (0.75f + 0.5f * noise));
      // The label: a rounded rectangle in (u, v) (u wraps), with soft edges of band_softness.
      float lu = u, mid = 0.5f * (can.label_u0 + can.label_u1);
      if (lu - mid > 0.5f) lu -= 1.0f;
      if (lu - mid < -0.5f) lu += 1.0f;
      float half_u = 0.5f * (can.label_u1 - can.label_u0), half_v = 0.5f * (can.label_v1 - can.label_v0);
      float qx = std::max(std::fabs(lu - mid) - (half_u - can.label_round), 0.0f);
      float qy = std::max(std::fabs(v - 0.5f * (can.label_v0 + can.label_v1)) - (half_v - can.label_round), 0.0f);
      float outside = std::sqrt(qx * qx + qy * qy) - can.label_round;
      float label = 1.0f - smoothstep(-can.softness, can.softness, outside);
      // Rust eats into the label: label and rust are exclusive, metal is what remains, so the three
      // are non-negative and sum to one before the final division (which only fixes rounding).
      float r = label * (1.0f - rust), b = rust, g = std::max(0.0f, 1.0f - r - b);
      float sum = r + g + b;
      float* texel = out + (std::size_t(j) * size + i) * 3;
      texel[0] = r / sum;
      texel[1] = g / sum;
      texel[2] = b / sum;
    }
  }
}
}  // namespace

void add_bidon_textures(TextureTable& table) {
  add_texture_generator(table, "label_decal",
      json{{"background", {0.8, 0.79, 0.74}},
           {"brand_color", {0.02, 0.1, 0.42}},
           {"accent_color", {0.8, 0.16, 0.03}},
           {"ink_color", {0.04, 0.04, 0.05}},
           {"white", {0.92, 0.92, 0.9}},
           {"band", {0.33, 0.57}},
           {"width", 0.21},
           {"aspect", 0.93},
           {"brand", "LAVEX"},
           {"tagline", "LESSIVE"},
           {"volume", "5L"},
           {"supersample", 4},
           {"seed", 4}},
      3, 1, true,
      "Detergent label (linear RGB, upload as sRGB) on paper `background`: a rounded panel centred at u = 0.5, "
      "`width` wide in u and spanning `band` [v0, v1] in v, `aspect` = its height / width on the can (keeps letters "
      "square). Top: a brand_color band with `brand` in white 5x7 letters; an accent wave; a logo (brand ring, "
      "accent disc, white drop pointing up) on the left; `tagline` and four lines of word blocks in ink_color "
      "(left-aligned, ragged right) on the right; an accent stripe; `volume` in big brand figures bottom left; a "
      "barcode (hashed from seed) bottom right. The rest of the band holds four back panels of small print, each "
      "hashed differently (a decal read at a wrong offset shows which). Letters the font lacks are blank. Nothing "
      "in it is mirror- or flip-symmetric. supersample^2 samples per texel on the front panel (2^2 on the back "
      "ones). Tiles (the band's ends in u meet; above and below it is paper).",
      generate_label_decal, 4);

  add_texture_generator(table, "brushed_metal",
      json{{"tint", {0.56, 0.57, 0.6}}, {"contrast", 0.12}, {"streak", 0.25}, {"seed", 2}}, 3, 1, true,
      "Brushed metal (linear RGB, upload as sRGB): white noise blurred along u (three wrapped box passes of "
      "streak * size texels) around tint with relative contrast; seed. Tiles.",
      generate_brushed_metal);

  add_texture_generator(table, "rust",
      json{{"frequency", 10},
           {"octaves", 5},
           {"warp", 0.04},
           {"grain", 0.22},
           {"streaks", 0.18},
           {"flakes", 0.6},
           {"pits", 0.6},
           {"pit_cells", 90},
           {"dark", {0.03, 0.012, 0.006}},
           {"mid", {0.12, 0.035, 0.01}},
           {"light", {0.36, 0.11, 0.025}},
           {"ochre", {0.55, 0.27, 0.06}},
           {"seed", 3}},
      3, 1, true,
      "Rust (linear RGB, upload as sRGB): domain-warped periodic fBm (integer base frequency, octaves, warp in uv) "
      "plus fine `grain` (16x the frequency) and `streaks` of fBm stretched along v (runs washed down the can), "
      "through the ramp dark -> mid -> light -> ochre; oxide flakes (3*frequency cells, each its own tone) with "
      "dark cracks of strength `flakes`; small dark pits in a share up to `pits` of pit_cells^2 cells, clustered "
      "by a coarse field; seed. Tiles.",
      generate_rust, 2);

  add_texture_generator(table, "blend_map",
      json{{"label_u", {0.045, 0.255}},
           {"label_band", {0.33, 0.57}},
           {"label_round", 0.013},
           {"band_softness", 0.002},
           {"wall_top", 0.63},
           {"rim", 0.22},
           {"edges_u", {0.309, 0.492, 0.809, 0.992}},
           {"handle_u", {0.02, 0.14, 0.66, 0.78}},
           {"rust_amount", 1.0},
           {"streaks", 70},
           {"pit_clusters", 12},
           {"rust_frequency", 6},
           {"seed", 5}},
      3, 1, false,
      "Material weights of the can (linear), laid out on the default can's uv: R = the label, a rounded rectangle "
      "label_u x label_band (corner label_round, edges band_softness); B = rust: ragged from the bottom up to v = "
      "rim, worn along the rounded vertical edges edges_u (up to the wall's top v = wall_top) and in patches on the "
      "shoulder's edge just above it, `streaks` streaks "
      "running down from the wall's top (under the shoulder; gathered at the edges and under the handle's legs "
      "handle_u, front and back), of length up to about 0.38 * rust_amount, and pit_clusters clusters of pits, some dripping; "
      "edges broken by fBm of rust_frequency; G = brushed metal elsewhere. Rust eats into the label; R+G+B = 1 at "
      "every texel. Tiles in u; not in v (it maps the can once).",
      generate_blend_map, 2);
}

}  // namespace shadelab::assets_detail
