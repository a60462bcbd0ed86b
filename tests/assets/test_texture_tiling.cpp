// Every tiling texture wraps: the step from the last column to the first (and the last row to the
// first) is no larger than a typical step between neighbouring interior columns (rows).
#include <algorithm>
#include <cstdio>
#include <vector>

#include "assets_test_support.hpp"

using namespace shadelab;
using nlohmann::json;

namespace {

struct SeamRatios {
  double columns, rows;                  // seam step / mean interior step
  double columns_of_max, rows_of_max;    // seam step / largest interior step
};

// Mean |difference| across the wrap divided by the mean |difference| between adjacent interior
// columns (rows), over the whole layer or the 16 next to the seam (the larger), all channels.
SeamRatios seam_ratios(const std::vector<float>& texels, int size, int channels) {
  auto at = [&](int i, int j, int c) { return double(texels[(std::size_t(j) * size + i) * channels + c]); };
  // step_u[i]: summed |difference| between column i and column i + 1 (wrapped); likewise rows.
  std::vector<double> step_u(size, 0.0), step_v(size, 0.0);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)
      for (int c = 0; c < channels; ++c) {
        step_u[i] += std::fabs(at((i + 1) % size, j, c) - at(i, j, c));
        step_v[j] += std::fabs(at(i, (j + 1) % size, c) - at(i, j, c));
      }
  auto ratio = [](double seam, double interior) { return interior > 0 ? seam / interior : (seam > 0 ? 1e9 : 0.0); };
  auto summary = [&](const std::vector<double>& steps, double* of_mean, double* of_max) {
    double mean = 0, largest = 0;
    for (int k = 0; k + 1 < size; ++k) {
      mean += steps[k];
      largest = std::max(largest, steps[k]);
    }
    // A feature that lies across the seam (the can's rounded edge at u = 0.992 in the blend map)
    // makes the steps there large on both sides: compare with the steps next to the seam too.
    double local = 0;
    for (int k = 0; k < 8; ++k) local += steps[k] + steps[size - 2 - k];
    *of_mean = ratio(steps[size - 1], std::max(mean / double(size - 1), local / 16.0));
    *of_max = ratio(steps[size - 1], largest);
  };
  SeamRatios out{};
  summary(step_u, &out.columns, &out.columns_of_max);
  summary(step_v, &out.rows, &out.rows_of_max);
  return out;
}

constexpr double allowed_ratio = 2.5;

}  // namespace

int test_texture_tiling(int, char*[]) {
  struct Case {
    const char* generator;
    json params;
    bool tiles_in_v;
  };
  const Case cases[] = {
      {"bricks", json::object(), true},
      {"bricks", json{{"rows", 6}, {"columns", 3}, {"seed", 9}}, true},
      {"normal_from_height", json::object(), true},
      {"brick_albedo", json::object(), true},
      {"label_decal", json::object(), true},
      {"brushed_metal", json::object(), true},
      {"rust", json::object(), true},
      {"blend_map", json::object(), false},  // maps the can once: wraps around it (u) only
      {"pebble_albedo", json::object(), true},
      {"caustics", json::object(), true},
      {"water_height", json::object(), true},
      {"river_bed", json::object(), true},
  };
  for (const Case& c : cases) {
    TextureRequest request;
    request.generator = c.generator;
    request.params = c.params;
    request.size = 256;
    request.layers = {0};
    TextureData t = generate_texture(request);
    SeamRatios r = seam_ratios(t.texels, t.width, t.channels);
    std::printf("%-20s seam step / mean interior step: columns %.3f rows %.3f; / largest interior step: %.3f %.3f\n",
                c.generator, r.columns, r.rows, r.columns_of_max, r.rows_of_max);
    CHECK_MSG(r.columns <= allowed_ratio, std::string(c.generator) + " wraps in u: " + std::to_string(r.columns));
    // The seam is also no larger than the largest step inside the texture.
    CHECK_MSG(r.columns_of_max <= 1.0, std::string(c.generator) + " wraps in u: " + std::to_string(r.columns_of_max));
    if (c.tiles_in_v) {
      CHECK_MSG(r.rows <= allowed_ratio, std::string(c.generator) + " wraps in v: " + std::to_string(r.rows));
      CHECK_MSG(r.rows_of_max <= 1.0, std::string(c.generator) + " wraps in v: " + std::to_string(r.rows_of_max));
    }
  }
  // A caustic frame other than 0 tiles too.
  TextureRequest caustic;
  caustic.generator = "caustics";
  caustic.size = 128;
  caustic.layers = {17};
  TextureData frame = generate_texture(caustic);
  std::vector<float> layer17(frame.texels.begin() + 17 * 128 * 128, frame.texels.begin() + 18 * 128 * 128);
  SeamRatios r17 = seam_ratios(layer17, 128, 1);
  CHECK(r17.columns <= allowed_ratio && r17.rows <= allowed_ratio);

  // The criterion can fail: a texture that does not tile (a ramp in u, noise-free) is caught.
  std::vector<float> ramp(64 * 64);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) ramp[j * 64 + i] = float(i) / 63.0f + 0.01f * float((i * 7 + j * 13) % 5);
  SeamRatios bad = seam_ratios(ramp, 64, 1);
  std::printf("control (ramp in u): columns %.3f rows %.3f\n", bad.columns, bad.rows);
  CHECK(bad.columns > allowed_ratio && bad.columns_of_max > 1.0);
  // The checker has hard edges, so the step criterion does not apply; check its parity instead:
  // an even square count puts opposite colours on both sides of the wrap, as at every interior edge.
  TextureRequest checker;
  checker.generator = "checker";
  checker.size = 64;
  TextureData board = generate_texture(checker);
  auto red = [&](int i, int j) { return board.texels[(std::size_t(j) * 64 + i) * 4]; };
  CHECK(red(63, 0) != red(0, 0) && red(0, 63) != red(0, 0) && red(63, 63) == red(0, 0) && red(7, 0) == red(0, 0));
  return TEST_RESULT();
}
