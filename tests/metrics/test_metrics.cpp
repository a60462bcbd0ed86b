// Metrics and image I/O on small images whose expected values are worked out by hand.
// Usage: test_metrics WORK_DIR
#include <random>
#include <vector>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>

#include "shadelab/error.hpp"
#include "shadelab/image.hpp"
#include "shadelab/metrics.hpp"

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  if (!ok) {
    std::printf("FAIL: %s\n", what.c_str());
    ++failures;
  }
}

void check_near(double actual, double expected, double tolerance, const std::string& what) {
  const bool ok = std::fabs(actual - expected) <= tolerance;
  std::printf("%s %-48s actual %.9g expected %.9g\n", ok ? "ok  " : "FAIL", what.c_str(), actual, expected);
  if (!ok) ++failures;
}

shadelab::Image from_values(int w, int h, int c, std::initializer_list<float> values) {
  shadelab::Image image(w, h, c);
  image.pixels.assign(values);
  return image;
}

void test_difference_stats() {
  using namespace shadelab;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Image reference = from_values(2, 2, 1, {0.0f, 0.5f, 1.0f, 0.25f});
  const Image test = from_values(2, 2, 1, {0.125f, 0.5f, 0.625f, nan});
  // |d| = 0.125, 0, 0.375, 1 (NaN counts as 1): sum d^2 = 0.015625 + 0.140625 + 1 = 1.15625.
  const DifferenceStats s = difference_stats(reference, test, 0.2);
  check_near(s.rmse, std::sqrt(1.15625 / 4.0), 1e-12, "rmse with one NaN");
  check_near(s.psnr, -10.0 * std::log10(1.15625 / 4.0), 1e-9, "psnr with one NaN");
  check_near(s.max_abs, 1.0, 0.0, "max_abs: NaN counts as 1");
  check_near(s.over_tolerance, 0.5, 0.0, "over_tolerance (2 of 4 pixels > 0.2)");
  check(s.nan_count == 1 && s.inf_count == 0, "one NaN, no Inf counted");

  const float inf = std::numeric_limits<float>::infinity();
  const Image rgb_reference = from_values(2, 1, 3, {0.0f, 0.0f, 0.0f, 0.5f, 0.5f, 0.5f});
  const Image rgb_test = from_values(2, 1, 3, {0.0f, -inf, 0.0f, 0.5f, 0.5f, 0.5f + 1.0f / 64.0f});
  const DifferenceStats t = difference_stats(rgb_reference, rgb_test, 2.0 / 255.0);
  // Values: 0, 1 (Inf), 0, 0, 0, 1/64 -> mse = (1 + 1/4096) / 6.
  check_near(t.rmse, std::sqrt((1.0 + 1.0 / 4096.0) / 6.0), 1e-12, "rmse with one -Inf");
  check(t.inf_count == 1 && t.nan_count == 0, "one Inf, no NaN counted");
  check_near(t.over_tolerance, 1.0, 0.0, "both pixels over 2/255 (Inf and 1/64)");

  const DifferenceStats same = difference_stats(reference, reference);
  check(std::isinf(same.psnr) && same.psnr > 0, "identical images: psnr is +inf");
  check_near(same.rmse, 0.0, 0.0, "identical images: rmse 0");
  check_near(same.over_tolerance, 0.0, 0.0, "identical images: nothing over tolerance");

  bool threw = false;
  try {
    difference_stats(reference, rgb_reference);
  } catch (const InputError&) {
    threw = true;
  }
  check(threw, "shape mismatch throws InputError");
}

void test_neighbourhood() {
  using namespace shadelab;
  // A vertical edge at x = 4 in the reference, at x = 5 in the test: a 1-px rasterisation shift.
  Image reference(8, 8, 1), test(8, 8, 1);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      reference.at(x, y, 0) = x < 4 ? 0.0f : 1.0f;
      test.at(x, y, 0) = x < 5 ? 0.0f : 1.0f;
    }
  const DifferenceStats shifted = difference_stats(reference, test);
  check_near(shifted.over_tolerance, 8.0 / 64.0, 0.0, "shifted edge fails plain tolerance (column 4)");
  check_near(neighbourhood_failure(reference, test), 0.0, 0.0, "shifted edge passes neighbourhood compare");
  check_near(neighbourhood_failure(reference, test, 0), 8.0 / 64.0, 0.0, "radius 0 is the plain compare");

  // A value found nowhere in the reference fails however close the neighbours are.
  test.at(1, 1, 0) = 0.5f;
  test.at(6, 6, 0) = std::numeric_limits<float>::quiet_NaN();
  check_near(neighbourhood_failure(reference, test), 2.0 / 64.0, 0.0, "wrong value and NaN fail");
  // A 2-px shift is not excused at radius 1.
  Image far(8, 8, 1);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) far.at(x, y, 0) = x < 6 ? 0.0f : 1.0f;
  check_near(neighbourhood_failure(reference, far), 8.0 / 64.0, 0.0, "2-px shift fails column 4");
}

void test_ssim() {
  using namespace shadelab;
  Image a(16, 12, 3, 0.5f), b(16, 12, 3, 0.25f);
  // Constant images: no variance, so SSIM = (2ab + C1) / (a^2 + b^2 + C1) everywhere.
  check_near(ssim(a, b), (2 * 0.5 * 0.25 + 1e-4) / (0.25 + 0.0625 + 1e-4), 1e-12, "ssim of two constants");
  Image textured(16, 12, 3);
  for (std::size_t i = 0; i < textured.pixels.size(); ++i) textured.pixels[i] = float((i * 37) % 101) / 100.0f;
  check_near(ssim(textured, textured), 1.0, 1e-12, "ssim of identical images");
  const Image map = ssim_map(a, b);
  check(map.width == 16 && map.height == 12 && map.channels == 1, "ssim_map is full size, one channel");
  check_near(map.at(0, 0, 0), (2 * 0.5 * 0.25 + 1e-4) / (0.25 + 0.0625 + 1e-4), 1e-6, "ssim_map corner value");
  bool threw = false;
  try {
    ssim(Image(10, 10, 3), Image(10, 10, 3));
  } catch (const InputError&) {
    threw = true;
  }
  check(threw, "ssim on images smaller than the 11x11 window throws InputError");
}

// SSIM written the plain way, in double: each pixel's 11x11 Gaussian window (scipy 'reflect'
// borders), its five moments, SSIM, and the mean over the pixels at least the radius from the
// border, averaged over the first three channels. An independent check of the SIMD kernel's
// strips, interleaved channels, row pairs, thread bands and non-adjacent (RGBA) channels.
struct DirectSsim {
  double mean = 0.0;
  std::vector<double> map;  // per pixel, averaged over the channels
};
DirectSsim direct_ssim(const shadelab::Image& x, const shadelab::Image& y) {
  const int w = x.width, h = x.height, channels = std::min(x.channels, 3), r = 5;
  double g[11], total = 0.0;
  for (int i = 0; i < 11; ++i) total += g[i] = std::exp(-0.5 * (i - r) * (i - r) / (1.5 * 1.5));
  for (double& v : g) v /= total;
  auto reflect = [](int i, int n) {
    while (i < 0 || i >= n) i = i < 0 ? -i - 1 : 2 * n - i - 1;
    return i;
  };
  DirectSsim out;
  out.map.assign(std::size_t(w) * h, 0.0);
  double sum = 0.0;
  for (int c = 0; c < channels; ++c)
    for (int py = 0; py < h; ++py)
      for (int px = 0; px < w; ++px) {
        double mx = 0, my = 0, mxx = 0, myy = 0, mxy = 0;
        for (int j = 0; j < 11; ++j)
          for (int i = 0; i < 11; ++i) {
            const double weight = g[i] * g[j];
            const double a = x.at(reflect(px + i - r, w), reflect(py + j - r, h), c);
            const double b = y.at(reflect(px + i - r, w), reflect(py + j - r, h), c);
            mx += weight * a, my += weight * b, mxx += weight * a * a, myy += weight * b * b, mxy += weight * a * b;
          }
        const double c1 = 1e-4, c2 = 9e-4;
        const double value = (2 * mx * my + c1) * (2 * (mxy - mx * my) + c2) /
                             ((mx * mx + my * my + c1) * (mxx - mx * mx + myy - my * my + c2));
        out.map[std::size_t(py) * w + px] += value / channels;
        if (px >= r && px < w - r && py >= r && py < h - r) sum += value;
      }
  out.mean = sum / (double(w - 2 * r) * (h - 2 * r) * channels);
  return out;
}

void test_ssim_against_direct() {
  using namespace shadelab;
  std::mt19937 rng(15122026);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::normal_distribution<float> noise(0.0f, 0.03f);
  // Widths across several strips and ragged last strips, odd heights (an odd last row in a
  // band), 1 to 4 channels (RGBA: the 4th is ignored), and a size that the pool splits in bands.
  const int shapes[][3] = {{11, 11, 1}, {23, 17, 1}, {15, 13, 2}, {64, 48, 3}, {37, 29, 4}, {131, 77, 3}};
  for (const auto& shape : shapes) {
    const int w = shape[0], h = shape[1], channels = shape[2];
    Image x(w, h, channels), y(w, h, channels);
    for (int py = 0; py < h; ++py)
      for (int px = 0; px < w; ++px)
        for (int c = 0; c < channels; ++c) {
          // A smooth field, a flat patch and noise, so windows range from flat to busy.
          const float smooth = 0.5f + 0.4f * std::sin(0.21f * px + 0.7f * c) * std::cos(0.17f * py);
          const float base = px < w / 3 ? 0.2f : (px % 7 < 3 ? unit(rng) : smooth);
          x.at(px, py, c) = base;
          y.at(px, py, c) = std::fmin(1.0f, std::fmax(0.0f, base + noise(rng)));
        }
    const DirectSsim expected = direct_ssim(x, y);
    const std::string name = std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(channels);
    // Both in double; they differ only in the order of the sums (1e-15 here).
    check_near(ssim(x, y), expected.mean, 1e-12, "ssim vs direct double " + name);
    const Image map = ssim_map(x, y);
    double worst = 0.0;
    for (std::size_t i = 0; i < expected.map.size(); ++i)
      worst = std::max(worst, std::fabs(double(map.pixels[i]) - expected.map[i]));
    // The map is stored in float: within float's rounding of values up to 1.
    check_near(worst, 0.0, 1e-7, "ssim_map vs direct double, largest difference " + name);
  }
}

// Hunt-adjusted L*a*b* of a linear RGB colour, in double, from the CIE definitions.
struct Lab {
  double l, a, b;
};
Lab hunt_lab(double r, double g, double b) {
  // FLIP's linear-sRGB-to-XYZ rationals and D65 white.
  const double x = (10135552.0 * r + 8788810.0 * g + 4435075.0 * b) / 24577794.0;
  const double y = (2613072.0 * r + 8788810.0 * g + 887015.0 * b) / 12288897.0;
  const double z = (1425312.0 * r + 8788810.0 * g + 70074185.0 * b) / 73733382.0;
  auto f = [](double t) { return t > std::pow(6.0 / 29.0, 3) ? std::cbrt(t) : t / (3 * std::pow(6.0 / 29.0, 2)) + 4.0 / 29.0; };
  const double fx = f(x / 0.950428545), fy = f(y), fz = f(z / 1.088900371);
  const double l = 116 * fy - 16;
  return {l, 0.01 * l * 500 * (fx - fy), 0.01 * l * 200 * (fy - fz)};
}
double hyab(Lab p, Lab q) { return std::fabs(p.l - q.l) + std::hypot(p.a - q.a, p.b - q.b); }

// On uniform images the CSF filters keep the colour and the edge/point detectors see nothing, so
// FLIP reduces to the redistributed colour distance (paper, eq. 2-4): checks the colour pipeline.
double expected_uniform_flip(double r0, double g0, double b0, double r1, double g1, double b1) {
  auto lin = [](double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); };
  const double cmax = std::pow(hyab(hunt_lab(0, 1, 0), hunt_lab(0, 0, 1)), 0.7);
  const double pccmax = 0.4 * cmax;
  const double d = std::pow(hyab(hunt_lab(lin(r0), lin(g0), lin(b0)), hunt_lab(lin(r1), lin(g1), lin(b1))), 0.7);
  return d < pccmax ? d * 0.95 / pccmax : 0.95 + (d - pccmax) / (cmax - pccmax) * 0.05;
}

void test_flip() {
  using namespace shadelab;
  Image black(24, 20, 3, 0.0f), white(24, 20, 3, 1.0f);
  const FlipResult bw = flip(black, white);
  check_near(bw.mean, expected_uniform_flip(0, 0, 0, 1, 1, 1), 1e-4, "flip black vs white (uniform)");
  check_near(bw.max - bw.min, 0.0, 1e-6, "flip of uniform images is uniform");

  Image grey(24, 20, 3, 0.5f), tinted(24, 20, 3);
  for (std::size_t p = 0; p < tinted.pixels.size(); p += 3) {
    tinted.pixels[p] = 0.55f, tinted.pixels[p + 1] = 0.5f, tinted.pixels[p + 2] = 0.45f;
  }
  const FlipResult gt = flip(grey, tinted);
  check_near(gt.mean, expected_uniform_flip(0.5, 0.5, 0.5, 0.55, 0.5, 0.45), 1e-4, "flip grey vs tinted (uniform)");
  check_near(gt.weighted_median, gt.mean, 1e-6, "weighted median of a uniform map is its value");

  const FlipResult same = flip(grey, grey);
  check_near(same.mean, 0.0, 0.0, "flip of identical images is 0");
  check_near(same.max, 0.0, 0.0, "flip of identical images: max 0");

  // An edge present in the reference only: the feature term makes the error near the edge larger
  // than a pure colour error of the same size far from it.
  Image edge(32, 32, 3, 0.2f);
  for (int y = 0; y < 32; ++y)
    for (int x = 16; x < 32; ++x)
      for (int c = 0; c < 3; ++c) edge.at(x, y, c) = 0.8f;
  Image flat(32, 32, 3, 0.2f);
  const FlipResult fe = flip(edge, flat);
  check(fe.error_map.width == 32 && fe.error_map.channels == 1, "flip error map is full size, one channel");
  check(fe.min >= 0.0 && fe.max <= 1.0, "flip errors lie in [0,1]");
  check(fe.error_map.at(16, 16, 0) > fe.error_map.at(30, 16, 0), "edge pixels score higher than the flat side");
  check(fe.first_quartile <= fe.weighted_median && fe.weighted_median <= fe.third_quartile, "quartiles ordered");

  // Images smaller than the filters (radius 10): every tap clamps to the edge, nothing breaks.
  const FlipResult tiny = flip(Image(1, 1, 3, 0.0f), Image(1, 1, 3, 1.0f));
  check_near(tiny.mean, bw.mean, 1e-5, "1x1 flip equals the uniform black/white value");
  const FlipResult small = flip(edge, edge);
  check_near(small.max, 0.0, 0.0, "identical 32x32 images: zero everywhere");
  const FlipResult grey_input = flip(Image(3, 2, 1, 0.0f), Image(3, 2, 1, 1.0f));
  check_near(grey_input.mean, bw.mean, 1e-5, "one-channel input is read as grey RGB");
}

void test_maps() {
  using namespace shadelab;
  const Image scalar = from_values(4, 1, 1, {0.0f, 0.5f, 1.0f, std::numeric_limits<float>::quiet_NaN()});
  const Image rgb = apply_magma(scalar);
  check(rgb.channels == 3 && rgb.width == 4, "magma gives RGB");
  check_near(rgb.at(0, 0, 0), 0.001462, 1e-7, "magma(0).r is the first entry");
  check_near(rgb.at(1, 0, 1), 0.214982, 1e-7, "magma(0.5).g is entry 128 (rounded index)");
  check_near(rgb.at(2, 0, 2), 0.749504, 1e-7, "magma(1).b is the last entry");
  check_near(rgb.at(3, 0, 1), 0.991438, 1e-7, "magma(NaN) shows as the worst error");

  const Image ref = from_values(2, 1, 3, {0.1f, 0.2f, 0.3f, 0.5f, 0.5f, 0.5f});
  const Image tst = from_values(2, 1, 3, {0.1f, 0.45f, 0.2f, 0.5f, std::numeric_limits<float>::quiet_NaN(), 0.5f});
  const Image err = abs_error_map(ref, tst);
  check_near(err.at(0, 0, 0), 0.25, 1e-6, "abs_error_map takes the largest channel difference");
  check_near(err.at(1, 0, 0), 1.0, 0.0, "abs_error_map: NaN is 1");
}

// encode_srgb8 and display_srgb8 look the byte up in a table of thresholds: it must be the
// formula's byte on both sides of every threshold and on a grid across [0, 1] and beyond.
void test_srgb8_table() {
  using namespace shadelab;
  auto from_bits = [](std::uint32_t bits) {
    float v;
    std::memcpy(&v, &bits, 4);
    return v;
  };
  long compared = 0, differ = 0;
  auto compare = [&](float v) {
    ++compared;
    if (srgb8_code_by_table(v) != srgb8_code_by_formula(v) && differ++ < 5)
      std::printf("srgb8 table differs at %.9g: %d, formula %d\n", double(v), srgb8_code_by_table(v),
                  srgb8_code_by_formula(v));
  };
  for (std::uint32_t bits = 0; bits <= 0x3F800000u + 4096; bits += 997) compare(from_bits(bits));
  for (int k = 1; k < 256; ++k) {
    // The formula's first value of code k, by bisection over the bit patterns of [0, 1].
    std::uint32_t lo = 0, hi = 0x3F800001u;
    while (lo < hi) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      if (srgb8_code_by_formula(from_bits(mid)) >= k) hi = mid;
      else lo = mid + 1;
    }
    for (std::uint32_t d = 0; d < 512; ++d) compare(from_bits(lo - 256 + d));
  }
  for (float v : {0.0f, -0.0f, -1.0f, 1.0f, 2.0f, 0.5f, std::numeric_limits<float>::infinity(),
                  -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(),
                  std::numeric_limits<float>::denorm_min()})
    compare(v);
  check(differ == 0, "the sRGB table gives the formula's byte (" + std::to_string(differ) + " of " +
                         std::to_string(compared) + " values differ)");
  check(srgb8_code_by_table(0.5f) == 188 && srgb8_code_by_table(1.0f) == 255 && srgb8_code_by_table(0.0f) == 0,
        "sRGB table: 0.5 -> 188, 1 -> 255, 0 -> 0");
  const Image linear = from_values(2, 1, 4, {0.5f, 0.2f, 1.0f, 0.5f, std::numeric_limits<float>::quiet_NaN(),
                                              0.001f, 3.0f, 1.0f});
  const Image shown = display_srgb8(linear), both = take_channels(encode_srgb8(linear), 3);
  check(shown.channels == 3 && shown.pixels == both.pixels, "display_srgb8 is take_channels(encode_srgb8(.), 3)");
}

void test_image_io(const std::filesystem::path& work) {
  using namespace shadelab;
  std::filesystem::remove_all(work);
  // Linear 0.5 -> sRGB 0.735357 -> 187.52 -> byte 188; alpha quantised but not encoded.
  const Image linear = from_values(2, 1, 4, {0.5f, 0.0f, 1.0f, 0.5f, std::numeric_limits<float>::quiet_NaN(),
                                              std::numeric_limits<float>::infinity(), -1.0f, 1.0f});
  const Image srgb = encode_srgb8(linear);
  check_near(srgb.at(0, 0, 0), 188.0 / 255.0, 1e-7, "encode_srgb8(0.5) = 188/255");
  check_near(srgb.at(0, 0, 2), 1.0, 0.0, "encode_srgb8(1) = 1");
  check_near(srgb.at(0, 0, 3), 128.0 / 255.0, 1e-7, "alpha quantised, not encoded");
  check_near(srgb.at(1, 0, 0), 0.0, 0.0, "NaN encodes to 0");
  check_near(srgb.at(1, 0, 1), 1.0, 0.0, "Inf clamps to 1");
  check_near(srgb.at(1, 0, 2), 0.0, 0.0, "negative clamps to 0");

  const Image rgb = take_channels(srgb, 3);
  check(rgb.channels == 3 && rgb.at(1, 0, 1) == srgb.at(1, 0, 1), "take_channels keeps the first channels");

  const std::filesystem::path png = work / "sub" / "pair.png";
  write_image(png, srgb);
  const Image back = read_image(png);
  bool same = back.width == 2 && back.height == 1 && back.channels == 4;
  for (std::size_t i = 0; same && i < back.pixels.size(); ++i) same = back.pixels[i] == srgb.pixels[i];
  check(same, "8-bit PNG round trip is exact (straight alpha, values/255)");

  const Image exr_in = from_values(2, 1, 3, {0.1f, -2.5f, 1e6f, 0.333333f, 7.0f, 1e-8f});
  const std::filesystem::path exr = work / "float.exr";
  write_image(exr, exr_in);
  const Image exr_back = read_image(exr);
  check(exr_back.pixels == exr_in.pixels, "float EXR round trip is exact");

  int leftovers = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(work))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) ++leftovers;
  check(leftovers == 0, "no temp files left beside written images");

  bool named = false;
  try {
    read_image(work / "no_such_image.png");
  } catch (const InputError& e) {
    named = e.file() == work / "no_such_image.png" && e.located().find("no_such_image.png") != std::string::npos;
  }
  check(named, "missing file: InputError names the file");

  const std::filesystem::path junk = work / "not_an_image.png";
  std::FILE* f = std::fopen(junk.c_str(), "w");
  std::fputs("this is not a PNG\n", f);
  std::fclose(f);
  bool rejected = false;
  try {
    read_image(junk);
  } catch (const InputError& e) {
    rejected = e.file() == junk;
  }
  check(rejected, "a non-image file: InputError names the file");
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path work = argc > 1 ? argv[1] : std::filesystem::temp_directory_path() / "metrics_unit";
  test_difference_stats();
  test_neighbourhood();
  test_ssim();
  test_ssim_against_direct();
  test_flip();
  test_maps();
  test_srgb8_table();
  test_image_io(work);
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? 0 : 1;
}
