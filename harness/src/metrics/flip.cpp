// LDR-FLIP (Andersson, Nilsson, Akenine-Möller, Oskarsson, Åström and Fairchild, "FLIP: A
// Difference Evaluator for Alternating Images", HPG 2020), validated against NVIDIA's FLIP v1.6
// C++ tool (tests/metrics): the formulas and constants are the paper's, and where the paper
// leaves a choice (float constants, the separated CSF of the blue-yellow channel, clamp-to-edge
// borders, the clamp to the RGB cube before CIELab, weighted percentiles) we follow the tool.
// The code is our own; FLIP is not packaged for Debian, so it is not linked. This file builds the
// filters and colour transforms and pools the error map; flip_simd.cpp does the per-pixel work.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <numbers>
#include <utility>
#include <vector>

#include "metrics/checks.hpp"
#include "metrics/flip_kernel.hpp"
#include "metrics/parallel_rows.hpp"
#include "shadelab/error.hpp"
#include "shadelab/metrics.hpp"

namespace shadelab {
namespace {

constexpr double kPi = std::numbers::pi;

// The paper's parameters: colour exponent qc, knee share pc and target pt of the colour-error
// remapping, feature filter width w (degrees) and feature exponent qf.
constexpr double kQc = 0.7, kPc = 0.4, kPt = 0.95, kFeatureWidth = 0.082, kQf = 0.5;
static_assert(kQf == 0.5, "flip_simd.cpp raises the feature difference to qf with a square root");

// Contrast sensitivity per opponent channel (the paper's a1, b1, a2, b2): in the spatial domain
// each channel is filtered by sum_i a_i sqrt(pi / b_i) exp(-pi^2 r^2 / b_i), r in degrees.
struct Csf {
  double a1, b1, a2, b2;
};
constexpr Csf kCsfY{1.0, 0.0047, 0.0, 1e-5}, kCsfCx{1.0, 0.0053, 0.0, 1e-5}, kCsfCz{34.1, 0.04, 13.5, 0.025};

// D65 reference white and its inverse as the tool writes them.
constexpr double kWhite[3] = {0.950428545, 1.000000000, 1.088900371};
constexpr double kInvWhite[3] = {1.052156925, 1.000000000, 0.918357670};
// Linear sRGB <-> XYZ (D65), the tool's values.
constexpr double kRgbToXyz[3][3] = {
    {10135552.0 / 24577794.0, 8788810.0 / 24577794.0, 4435075.0 / 24577794.0},
    {2613072.0 / 12288897.0, 8788810.0 / 12288897.0, 887015.0 / 12288897.0},
    {1425312.0 / 73733382.0, 8788810.0 / 73733382.0, 70074185.0 / 73733382.0}};
constexpr double kXyzToRgb[3][3] = {{3.241003275, -1.537398934, -0.498615861},
                                    {-0.969224334, 1.875930071, 0.041554224},
                                    {0.055639423, -0.204011202, 1.057148933}};

using Mat3 = std::array<std::array<double, 3>, 3>;
using Vec3 = std::array<double, 3>;

Mat3 product(const Mat3& a, const Mat3& b) {
  Mat3 p{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) p[i][j] += a[i][k] * b[k][j];
  return p;
}
Vec3 times(const Mat3& m, const Vec3& v) {
  Vec3 out{};
  for (int i = 0; i < 3; ++i) out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  return out;
}
Mat3 to_mat(const double (&m)[3][3]) { return {{{m[0][0], m[0][1], m[0][2]}, {m[1][0], m[1][1], m[1][2]}, {m[2][0], m[2][1], m[2][2]}}}; }
Mat3 diagonal(const double (&v)[3]) { return {{{v[0], 0, 0}, {0, v[1], 0}, {0, 0, v[2]}}}; }
void store(const Mat3& m, float* out) {
  for (int i = 0; i < 9; ++i) out[i] = float(m[i / 3][i % 3]);
}

// Linear sRGB -> XYZ relative to the white point.
Mat3 rgb_to_xyzn() { return product(diagonal(kInvWhite), to_mat(kRgbToXyz)); }

// Hunt-adjusted CIELab of a linear sRGB colour: the chromatic axes scaled by L / 100, so that
// dark colours differ less in chroma (the paper's Hunt effect term).
Vec3 hunt_lab(const Vec3& rgb) {
  auto f = [](double t) {  // CIELab's companding function (CIE 15)
    constexpr double delta = 6.0 / 29.0;
    return t > delta * delta * delta ? std::cbrt(t) : t / (3.0 * delta * delta) + 4.0 / 29.0;
  };
  const Vec3 xyzn = times(rgb_to_xyzn(), rgb);
  const double fx = f(xyzn[0]), fy = f(xyzn[1]), fz = f(xyzn[2]);
  const double lightness = 116.0 * fy - 16.0;
  return {lightness, 0.01 * lightness * 500.0 * (fx - fy), 0.01 * lightness * 200.0 * (fy - fz)};
}

// HyAB (Abasi et al. 2020): city-block distance in lightness, Euclidean in the chromatic plane.
double hyab(const Vec3& p, const Vec3& q) { return std::fabs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]); }

detail::FlipColour make_colour() {
  detail::FlipColour c{};
  const Mat3 xyzn = rgb_to_xyzn();
  // YyCxCz, the linearised CIELab of the paper: Yy = 116 Y/Yn - 16, Cx = 500 (X/Xn - Y/Yn),
  // Cz = 200 (Y/Yn - Z/Zn).
  const Mat3 opponent_of_xyzn{{{0, 116, 0}, {500, -500, 0}, {0, 200, -200}}};
  store(product(opponent_of_xyzn, xyzn), c.linear_to_opponent);
  c.opponent_offset[0] = -16.0f, c.opponent_offset[1] = 0.0f, c.opponent_offset[2] = 0.0f;
  for (int i = 0; i < 3; ++i) c.linear_to_grey[i] = float(xyzn[1][i]);
  // And back: Y/Yn = (Yy + 16) / 116, X/Xn = Y/Yn + Cx / 500, Z/Zn = Y/Yn - Cz / 200.
  const Mat3 xyzn_of_opponent{{{1 / 116.0, 1 / 500.0, 0}, {1 / 116.0, 0, 0}, {1 / 116.0, 0, -1 / 200.0}}};
  const Mat3 back = product(product(to_mat(kXyzToRgb), diagonal(kWhite)), xyzn_of_opponent);
  store(back, c.opponent_to_linear);
  for (int i = 0; i < 3; ++i) c.linear_offset[i] = float(16.0 * back[i][0]);
  store(xyzn, c.linear_to_xyzn);
  // The largest colour difference FLIP expects, between pure green and pure blue.
  const double max_distance = std::pow(hyab(hunt_lab({0, 1, 0}), hunt_lab({0, 0, 1})), kQc);
  const double knee = kPc * max_distance;
  c.exponent = float(kQc);
  c.knee = float(knee);
  c.knee_target = float(kPt);
  c.below_knee_scale = float(kPt / knee);
  c.above_knee_scale = float((1.0 - kPt) / (max_distance - knee));
  return c;
}

// The 1D factors of a channel's CSF: each Gaussian term a sqrt(pi/b) exp(-pi^2 (x^2 + y^2) / b)
// is the product of two factors sqrt(a sqrt(pi/b)) exp(-pi^2 x^2 / b), and both factors are scaled
// so that the 2D kernel, the sum of the terms, sums to 1 over the taps.
std::vector<std::vector<double>> csf_factors(const Csf& csf, int radius, double ppd) {
  std::vector<std::vector<double>> factors;
  double kernel_sum = 0.0;
  for (auto [a, b] : {std::pair{csf.a1, csf.b1}, std::pair{csf.a2, csf.b2}}) {
    if (a == 0.0) continue;
    std::vector<double> taps(2 * radius + 1);
    double sum = 0.0;
    for (int i = -radius; i <= radius; ++i) {
      const double x = i / ppd;  // degrees
      sum += taps[i + radius] = std::sqrt(a * std::sqrt(kPi / b)) * std::exp(-kPi * kPi * x * x / b);
    }
    kernel_sum += sum * sum;
    factors.push_back(std::move(taps));
  }
  for (auto& taps : factors)
    for (double& t : taps) t /= std::sqrt(kernel_sum);
  return factors;
}

// Scales the positive taps to sum to 1 and the negative ones to -1, so that a derivative filter
// answers a unit step (edge) or a unit line (point) the same at every filter width.
void balance_lobes(std::vector<double>& taps) {
  double positive = 0.0, negative = 0.0;
  for (double t : taps) (t > 0 ? positive : negative) += std::fabs(t);
  for (double& t : taps) t /= t > 0 ? positive : negative;
}

std::vector<float> to_float(const std::vector<double>& v) { return {v.begin(), v.end()}; }

detail::FlipFilters make_filters(double ppd) {
  detail::FlipFilters f;
  // Three standard deviations of the widest CSF Gaussian, in pixels.
  const double widest_b = std::max({kCsfY.b1, kCsfY.b2, kCsfCx.b1, kCsfCx.b2, kCsfCz.b1, kCsfCz.b2});
  f.spatial_radius = int(std::ceil(3.0 * std::sqrt(widest_b / (2.0 * kPi * kPi)) * ppd));
  f.y = to_float(csf_factors(kCsfY, f.spatial_radius, ppd)[0]);
  f.cx = to_float(csf_factors(kCsfCx, f.spatial_radius, ppd)[0]);
  const auto cz = csf_factors(kCsfCz, f.spatial_radius, ppd);
  f.cz1 = to_float(cz[0]);
  f.cz2 = to_float(cz[1]);

  // Edges and points: first and second derivatives of a Gaussian of sd w/2 degrees.
  const double sd = 0.5 * kFeatureWidth * ppd;  // pixels
  f.feature_radius = int(std::ceil(3.0 * sd));
  const int taps = 2 * f.feature_radius + 1;
  std::vector<double> gauss(taps), edge(taps), point(taps);
  double gauss_sum = 0.0;
  for (int i = 0; i < taps; ++i) {
    const double x = i - f.feature_radius;
    const double g = std::exp(-x * x / (2.0 * sd * sd));
    gauss_sum += gauss[i] = g;
    edge[i] = -x / (sd * sd) * g;                         // g'(x)
    point[i] = (x * x / (sd * sd) - 1.0) / (sd * sd) * g;  // g''(x)
  }
  for (double& g : gauss) g /= gauss_sum;
  balance_lobes(edge);
  balance_lobes(point);
  f.gauss = to_float(gauss), f.edge = to_float(edge), f.point = to_float(point);
  return f;
}

// sRGB (IEC 61966-2-1) decoding of the 256 8-bit levels, in float as the tool computes it.
const std::array<float, 256>& srgb_decode_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int k = 0; k < 256; ++k) {
      const float s = float(k) / 255.0f;
      t[k] = s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
    }
    return t;
  }();
  return table;
}

// Per-thread buffer reused across calls: fresh pages cost more than the sort on this VM.
std::vector<std::uint32_t>& reused_buffer(int which) {
  thread_local std::vector<std::uint32_t> buffers[2];
  return buffers[which];
}

// The radix sort's key of an error: its bits, ascending with the value for non-negative floats.
std::uint32_t sort_key(float value) {
  const float v = value > 0.0f ? value : 0.0f;  // -0 and (impossible) negatives sort as 0
  std::uint32_t k;
  std::memcpy(&k, &v, sizeof v);
  return k;
}

// How many keys have each value of each of the sort's three digits (11, 11 and 10 bits).
using DigitCounts = std::array<std::array<std::uint32_t, 2048>, 3>;
void count_digits(const float* values, std::size_t count, DigitCounts& counts) {
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t k = sort_key(values[i]);
    ++counts[0][k & 2047u], ++counts[1][(k >> 11) & 2047u], ++counts[2][k >> 22];
  }
}

// Ascending sort of non-negative floats by their bit patterns (LSD radix, 11+11+10 bits): several
// times faster than std::sort on a quarter-megapixel error map. Returns the keys. `counts` are
// the values' digit counts (count_digits, done by the bands while their rows are in cache);
// `visit` sees every value in row-major order during the first pass, which has the time for it.
template <class Visit>
const std::vector<std::uint32_t>& sorted_keys(const std::vector<float>& values, DigitCounts& counts, Visit&& visit) {
  std::vector<std::uint32_t>& keys = reused_buffer(0);
  std::vector<std::uint32_t>& scratch = reused_buffer(1);
  keys.resize(values.size());
  scratch.resize(values.size());
  for (int pass = 0; pass < 3; ++pass) {
    const int shift = 11 * pass;
    std::uint32_t running = 0;
    for (std::uint32_t& c : counts[pass]) running += std::exchange(c, running);
    if (pass == 0) {
      for (float value : values) {
        visit(value);
        const std::uint32_t k = sort_key(value);
        scratch[counts[0][k & 2047u]++] = k;
      }
    } else {
      for (std::uint32_t k : keys) scratch[counts[pass][(k >> shift) & 2047u]++] = k;
    }
    keys.swap(scratch);
  }
  return keys;
}

// The FLIP tool's weighted percentile (pooling::getPercentile with bWeighted): walk the sorted
// values, each weighted by itself, and return the first at which the running sum exceeds
// share * total. Sums are float, in the tool's order, so the figures match what it prints
// (a double sum moves the quartiles by ~3e-6 on the shared 512x512 pair). The three quartiles
// come from one walk: the running sum is the same for all three.
std::array<float, 3> tool_weighted_quartiles(const std::vector<std::uint32_t>& sorted, float tool_total) {
  const float limits[3] = {0.25f * tool_total, 0.5f * tool_total, 0.75f * tool_total};
  std::array<float, 3> found{};  // every error is 0: the tool reports 0 too
  int next = 0;
  float running = 0.0f;
  for (std::uint32_t key : sorted) {
    float v;
    std::memcpy(&v, &key, sizeof v);
    running += v;
    while (next < 3 && running > limits[next]) found[next++] = v;
    if (next == 3) break;
  }
  return found;
}

}  // namespace

FlipResult flip(const Image& reference_srgb, const Image& test_srgb, double pixels_per_degree) {
  detail::require_same_shape(reference_srgb, test_srgb, "flip");
  if (!(pixels_per_degree > 0.0) || !std::isfinite(pixels_per_degree))
    throw InputError(fmt::format("flip: pixels per degree must be positive, got {}", pixels_per_degree));
  const int w = reference_srgb.width, h = reference_srgb.height;
  const std::size_t n = std::size_t(w) * h;
  // In float, as the tool computes its geometry: the filters then have its exact widths.
  const double ppd = float(pixels_per_degree);
  const detail::FlipFilters filters = make_filters(ppd);
  const detail::FlipColour colour = make_colour();

  FlipResult result;
  result.error_map = Image(w, h, 1);
  const long row_work = long(w) * 2 * 600;  // multiply-adds per row, both images
  DigitCounts counts{};
  std::mutex counts_mutex;
  detail::parallel_rows(h, row_work, [&](int y0, int y1) {
    detail::FlipBand band;
    band.reference = reference_srgb.pixels.data();
    band.test = test_srgb.pixels.data();
    band.width = w, band.height = h, band.stride = reference_srgb.channels;
    band.y0 = y0, band.y1 = y1;
    band.filters = &filters;
    band.colour = &colour;
    band.decode_table = srgb_decode_table().data();
    band.error = result.error_map.pixels.data();
    detail::flip_band(band);
    // The sort's counting pass, on this band's rows while they are in this core's cache.
    DigitCounts mine{};
    count_digits(band.error + std::size_t(y0) * w, std::size_t(y1 - y0) * w, mine);
    const std::lock_guard lock(counts_mutex);
    for (int digit = 0; digit < 3; ++digit)
      for (int b = 0; b < 2048; ++b) counts[digit][b] += mine[digit][b];
  });

  const std::vector<float>& errors = result.error_map.pixels;
  // The tool's float sum in row-major order (its mean and percentile threshold use it), so our
  // mean is the number the tool prints, not a more exact one that differs by ~1e-6.
  float tool_total = 0.0f;
  float lo = errors[0], hi = errors[0];
  const std::vector<std::uint32_t>& sorted = sorted_keys(errors, counts, [&](float e) {
    tool_total += e;
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  });
  result.mean = tool_total / float(n);
  result.min = lo;
  result.max = hi;
  const std::array<float, 3> quartiles = tool_weighted_quartiles(sorted, tool_total);
  result.first_quartile = quartiles[0];
  result.weighted_median = quartiles[1];
  result.third_quartile = quartiles[2];
  return result;
}

}  // namespace shadelab
