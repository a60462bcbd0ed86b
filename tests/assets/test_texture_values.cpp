// Texture generators: value ranges, the blend map's partition of unity, brick determinism, the
// normal map's geometry (unit length, flat = (0,0,1), slope sign and size), and input errors.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "assets_test_support.hpp"
#include "shadelab/error.hpp"

using namespace shadelab;
using nlohmann::json;

namespace {

TextureData make(const std::string& generator, json params, int size) {
  TextureRequest request;
  request.generator = generator;
  request.params = std::move(params);
  request.size = size;
  return generate_texture(request);
}

float texel(const TextureData& t, int i, int j, int c, int layer = 0) {
  return t.texels[((std::size_t(layer) * t.height + j) * t.width + i) * t.channels + c];
}

void check_all_generators_in_range() {
  for (const auto& [name, info] : texture_generators()) {
    TextureRequest request;
    request.generator = name;
    request.size = 64;
    if (info.layers > 1) request.layers = {0};
    TextureData t = generate_texture(request);
    CHECK_MSG(t.width == 64 && t.height == 64 && t.channels == info.channels && t.layers == info.layers, name);
    CHECK_MSG(t.srgb == info.srgb, name);
    CHECK_MSG(!info.description.empty() && info.defaults.is_object(), name);
    float lo = 1e9f, hi = -1e9f;
    bool finite = true;
    for (float x : t.texels) {
      finite = finite && std::isfinite(x);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    // A height about the water's rest level is signed: [-1, 1], stored as float (r16f).
    const float lowest = name == "water_height" ? -1.0f : 0.0f;
    CHECK_MSG(finite && lo >= lowest && hi <= 1.0f, name + " in range: " + std::to_string(lo) + ".." + std::to_string(hi));
    if (name != "constant") CHECK_MSG(hi - lo > 0.05f, name + " is not flat");
    Image image = t.layer(0);
    CHECK_MSG(image.width == 64 && image.channels == info.channels && image.pixels[5] == t.texels[5], name);
  }
}

void check_blend_map() {
  TextureData blend = make("blend_map", json::object(), 256);
  double worst = 0.0, rust_low = 0.0, rust_high = 0.0;
  for (int j = 0; j < blend.height; ++j)
    for (int i = 0; i < blend.width; ++i) {
      double sum = 0.0;
      for (int c = 0; c < 3; ++c) {
        float w = texel(blend, i, j, c);
        CHECK(w >= 0.0f && w <= 1.0f);
        sum += w;
      }
      worst = std::max(worst, std::fabs(sum - 1.0));
      if (j < blend.height / 4) rust_low += texel(blend, i, j, 2);
      if (j >= 3 * blend.height / 4) rust_high += texel(blend, i, j, 2);
    }
  std::printf("blend_map: max |R+G+B-1| = %.3g, rust in the lowest quarter %.3f vs highest %.3f\n", worst,
              rust_low / (256.0 * 64), rust_high / (256.0 * 64));
  CHECK_MSG(worst < 1e-5, std::to_string(worst));
  CHECK_MSG(rust_low > 2.0 * rust_high && rust_low > 0.0, "rust denser at small v");
  // The label patch (u 0.045..0.255, v 0.33..0.57): in its middle the label (where no rust)
  // dominates, beside it and below it there is none.
  int middle = int(0.45 * 256), below = int(0.3 * 256);
  double label_middle = 0, label_beside = 0, label_below = 0, metal_below = 0;
  for (int i = 0; i < 256; ++i) {
    float u = (i + 0.5f) / 256.0f;
    if (u > 0.06f && u < 0.24f) label_middle += texel(blend, i, middle, 0) / (0.18 * 256);
    if (u > 0.3f) label_beside += texel(blend, i, middle, 0);
    label_below += texel(blend, i, below, 0);
    metal_below += texel(blend, i, below, 1);
  }
  CHECK_MSG(label_middle > 0.6, std::to_string(label_middle));
  CHECK(label_beside == 0.0);
  CHECK(label_below == 0.0);
  CHECK(metal_below / 256 > 0.3);
  // Streaks run down from the wall's top (v = 0.63): rust just under it, hardly any on the
  // shoulder above; and the rounded edges (edges_u) rust more than the faces between them.
  double under = 0, over = 0, at_edges = 0, on_faces = 0;
  int edge_count = 0, face_count = 0;
  for (int j = 0; j < 256; ++j)
    for (int i = 0; i < 256; ++i) {
      float u = (i + 0.5f) / 256.0f, v = (j + 0.5f) / 256.0f, b = texel(blend, i, j, 2);
      if (v > 0.55f && v < 0.63f) under += b;
      if (v > 0.68f && v < 0.76f) over += b;  // above the shoulder's edge (0.63..0.67), which wears in patches
      if (v > 0.3f && v < 0.6f) {
        bool edge = false;
        for (float e : {0.309f, 0.492f, 0.809f, 0.992f}) edge = edge || std::fabs(u - e) < 0.008f;
        (edge ? at_edges : on_faces) += b;
        ++(edge ? edge_count : face_count);
      }
    }
  std::printf("blend_map: rust under the wall's top %.3f, over it %.3f; at the edges %.3f, on the faces %.3f\n",
              under / (256 * 0.08 * 256), over / (256 * 0.08 * 256), at_edges / edge_count, on_faces / face_count);
  CHECK(under > 4.0 * over && under > 0.0);
  CHECK(at_edges / edge_count > 2.0 * on_faces / face_count);
}

void check_bricks_determinism() {
  TextureData a = make("bricks", json::object(), 128), b = make("bricks", json::object(), 128);
  CHECK(a.texels == b.texels);
  TextureData c = make("bricks", json{{"seed", 2}}, 128);
  double difference = 0.0;
  for (std::size_t k = 0; k < a.texels.size(); ++k) difference += std::fabs(a.texels[k] - c.texels[k]);
  CHECK_MSG(difference / double(a.texels.size()) > 1e-3, "another seed gives another texture");
  // Layout: a brick centre is high, a joint is low.
  TextureData flat = make("bricks", json{{"noise", 0.0}, {"top_variation", 0.0}}, 256);
  CHECK_NEAR(texel(flat, 32, 16, 0), 1.0, 1e-6);  // row 0, column 0 centre: u = 0.125, v = 0.0625
  CHECK_NEAR(texel(flat, 0, 16, 0), 0.1, 1e-6);   // the joint at u = 0 on an even row: mortar height
  CHECK_NEAR(texel(flat, 0, 48, 0), 1.0, 1e-6);   // odd rows shift by half a brick: u = 0 is a brick centre
}

void check_normal_map() {
  const int size = 256;
  const double scale = 0.05, mortar = 0.012, bevel = 0.03, mortar_height = 0.1;
  json source = {{"generator", "bricks"}, {"params", {{"noise", 0.0}, {"top_variation", 0.0}}}};
  TextureData normal = make("normal_from_height", json{{"source", source}, {"height_scale", scale}}, size);
  CHECK(normal.channels == 3 && !normal.srgb);
  double worst_length = 0.0;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      double n[3], length = 0.0;
      for (int c = 0; c < 3; ++c) {
        n[c] = 2.0 * texel(normal, i, j, c) - 1.0;
        length += n[c] * n[c];
      }
      worst_length = std::max(worst_length, std::fabs(std::sqrt(length) - 1.0));
    }
  CHECK_MSG(worst_length < 1e-5, std::to_string(worst_length));
  // A flat brick top (centre of row 0, column 0) and the flat joint: (0, 0, 1).
  for (int c = 0; c < 3; ++c) CHECK_NEAR(2.0 * texel(normal, 32, 16, c) - 1.0, c == 2 ? 1.0 : 0.0, 1e-6);
  // Row 0, brick of column 1 spans u in [0.25, 0.5]; v = 0.0625 is its middle. Its left bevel rises
  // with +u, so the normal leans to -x; its right bevel falls, so it leans to +x.
  double min_x = 1, max_x = -1;
  for (int i = 64; i < 128; ++i) {
    double nx = 2.0 * texel(normal, i, 16, 0) - 1.0;
    if (i < 96) min_x = std::min(min_x, nx); else max_x = std::max(max_x, nx);
    CHECK(i < 96 ? nx <= 1e-6 : nx >= -1e-6);
  }
  // Largest slope of the smoothstep bevel: s * (1 - mortar_height) * 1.5 / bevel per uv unit.
  double slope = scale * (1.0 - mortar_height) * 1.5 / bevel, expected = slope / std::sqrt(1 + slope * slope);
  std::printf("normal map: steepest bevel n.x = %.4f (analytic %.4f), max |len-1| = %.2g\n", -min_x, expected, worst_length);
  CHECK_NEAR(-min_x, expected, 0.03);
  CHECK_NEAR(max_x, expected, 0.03);
  // +Y up (OpenGL): the bottom edge of a brick rises toward +v, so green < 0.5 there; the top edge
  // falls toward +v, so green > 0.5. Row 0 spans v in [0, 0.125]; u = 0.375 is a brick middle.
  double bottom_edge_y = 2.0 * texel(normal, 96, int((mortar + 0.5 * bevel) * size), 1) - 1.0;
  double top_edge_y = 2.0 * texel(normal, 96, int((0.125 - mortar - 0.5 * bevel) * size), 1) - 1.0;
  CHECK_MSG(bottom_edge_y < -0.5, std::to_string(bottom_edge_y));
  CHECK_MSG(top_edge_y > 0.5, std::to_string(top_edge_y));
  (void)mortar;
  // height_scale = 0: a flat surface everywhere.
  TextureData flat = make("normal_from_height", json{{"source", source}, {"height_scale", 0.0}}, 64);
  bool all_flat = true;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i)
      all_flat = all_flat && texel(flat, i, j, 0) == 0.5f && texel(flat, i, j, 1) == 0.5f && texel(flat, i, j, 2) == 1.0f;
  CHECK(all_flat);
}

// Levels as the parallax lab sets them: plateaus at exactly 0 (mortar) and exactly 1 (the tallest
// brick tops), so the steep/POM rule for a hit on the very first sample is exercised.
void check_bricks_levels() {
  TextureData plain = make("bricks", json::object(), 512);
  TextureData levels = make("bricks", json{{"level_low", 0.115}, {"level_high", 0.97}}, 512);
  std::size_t zeros = 0, ones = 0;
  for (float h : levels.texels) {
    zeros += h == 0.0f;
    ones += h == 1.0f;
  }
  const double n = double(levels.texels.size());
  std::printf("bricks with levels [0.115, 0.97]: %.2f%% at 0, %.2f%% at 1\n", 100.0 * zeros / n, 100.0 * ones / n);
  CHECK_MSG(zeros / n > 0.01 && ones / n > 0.01, "both plateaus cover at least 1% of the texels");
  std::size_t plain_extremes = 0;
  for (float h : plain.texels) plain_extremes += h == 0.0f || h == 1.0f;
  CHECK_MSG(plain_extremes == 0, "the defaults (levels 0 and 1) leave the height map as it was");
}

void check_input_errors() {
  CHECK_THROWS_WITH(InputError, make("brick", json::object(), 8), "brick'", "bricks", "caustics", "normal_from_height");
  CHECK_THROWS_WITH(InputError, make("bricks", json{{"row", 8}}, 8), "'row'", "rows", "columns", "seed");
  CHECK_THROWS_WITH(InputError, make("bricks", json{{"rows", 8.5}}, 8), "rows", "integer");
  CHECK_THROWS_WITH(InputError, make("bricks", json{{"mortar", "wide"}}, 8), "mortar", "number");
  CHECK_THROWS_WITH(InputError, make("constant", json{{"color", {1, 0, 0}}}, 8), "color", "array of 4");
  CHECK_THROWS_WITH(InputError, make("bricks", json::object(), 0), "size");
  CHECK_THROWS_WITH(InputError, make("normal_from_height", json{{"source", {{"generator", "rust"}}}}, 8), "rust", "one");
  CHECK_THROWS_WITH(InputError, make("normal_from_height", json{{"source", {{"generator", "bricks"}, {"params", {{"rowz", 2}}}}}}, 8),
                    "rowz", "rows");
  TextureRequest out_of_range;
  out_of_range.generator = "caustics";
  out_of_range.layers = {32};
  CHECK_THROWS_WITH(InputError, generate_texture(out_of_range), "layer 32");
  // Integral floats are accepted where an integer is expected (TOML may spell 8 as 8.0).
  CHECK(make("bricks", json{{"rows", 8.0}}, 16).texels == make("bricks", json::object(), 16).texels);
}

// The water's height map: zero mean (the water level stays where water_level puts it), largest
// |h| exactly 1 (the amplitude uniform is the waves' height), not flat, deterministic, and
// another seed another sea.
void check_water_height() {
  TextureData h = make("water_height", json::object(), 128);
  double sum = 0, peak = 0, spread = 0;
  for (float x : h.texels) sum += x, peak = std::max(peak, double(std::fabs(x)));
  const double mean = sum / double(h.texels.size());
  for (float x : h.texels) spread += (x - mean) * (x - mean);
  const double rms = std::sqrt(spread / double(h.texels.size()));
  std::printf("water_height 128: mean %.2e, max |h| %.6f, rms %.3f\n", mean, peak, rms);
  CHECK_MSG(std::fabs(mean) < 1e-4, std::to_string(mean));
  CHECK_NEAR(peak, 1.0, 1e-5);
  CHECK_MSG(rms > 0.15 && rms < 0.6, std::to_string(rms));
  CHECK(make("water_height", json::object(), 128).texels == h.texels);
  CHECK(make("water_height", json{{"seed", 6}}, 128).texels != h.texels);
  // Choppiness sharpens the crests: the highest crest rises further above the mean than the
  // deepest trough falls below it.
  TextureData chop = make("water_height", json{{"choppiness", 0.6}}, 128);
  const auto [lo, hi] = std::minmax_element(chop.texels.begin(), chop.texels.end());
  CHECK_MSG(*hi > -*lo, std::to_string(*hi) + " " + std::to_string(*lo));
}

}  // namespace

int test_texture_values(int, char*[]) {
  check_all_generators_in_range();
  check_blend_map();
  check_bricks_determinism();
  check_bricks_levels();
  check_normal_map();
  check_input_errors();
  check_water_height();
  return TEST_RESULT();
}
