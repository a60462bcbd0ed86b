// SSIM's separable Gaussian filtering of the moments (x, y, x² + y², xy) in double, the vectors
// as wide as the CPU allows (Highway, compiled once per target in simd_targets.hpp).
// - A row is filtered as its interleaved channel values (taps `channels` values apart), so all
//   channels of a pixel go through one pass and the image is read by vector.
// - Column strips keep the ring of horizontally filtered rows in L1; the image rows a strip will
//   need are prefetched (a strip walks down the image at a stride the hardware does not follow).
// - The horizontal pass forms the four products from the two values loaded at each tap instead
//   of filtering four stored product rows: half the loads, which are what it waits on.
// - The vertical pass makes two output rows per step from 12 ring rows loaded once, keeps its
//   sums in registers and turns them into SSIM at once. Nothing image-sized is allocated.
// Double, not float: in float E[x²] - E[x]² cancels to ~1e-8, which SSIM divides by C2 = 9e-4
// (measured: up to 2e-5 per pixel, 7e-7 on the mean of a 64x64 render pair; see the README).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "metrics/ssim_simd.cpp"
#include "metrics/simd_targets.hpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target
#include <hwy/highway.h>
#include <hwy/aligned_allocator.h>
#include <hwy/cache_control.h>

#include <algorithm>

#include "metrics/ssim_kernel.hpp"

#ifndef SHADELAB_SSIM_SIMD_ONCE
#define SHADELAB_SSIM_SIMD_ONCE
namespace shadelab::detail {
// x, y, x² + y², xy: SSIM needs the two variances only as a sum, so four fields do for five.
inline constexpr int kSsimFields = 4;
// Values (not pixels) per column strip, rounded up to whole pixels of whole vectors: the ring
// (4 fields x 12 rows) stays in L1.
inline constexpr int kSsimStripValues = 96;
inline constexpr int kSsimRingRows = kSsimTaps + 1;  // the window rows of two output rows
inline constexpr int kSsimPrefetchRows = 4;          // how far ahead the image rows are asked for
inline constexpr double kSsimC1 = 0.01 * 0.01, kSsimC2 = 0.03 * 0.03;  // (K * data_range)^2, range 1

// scipy.ndimage 'reflect' (half-sample symmetric: d c b a | a b c d | d c b a), any distance.
inline int ssim_reflect(int i, int n) {
  const int period = 2 * n;
  i %= period;
  if (i < 0) i += period;
  return i < n ? i : period - 1 - i;
}

// Per-thread scratch, reused across calls (pool threads live for the process): on this VM page
// faults on fresh buffers cost more than the filtering itself.
inline double* ssim_scratch(std::size_t doubles) {
  thread_local hwy::AlignedFreeUniquePtr<double[]> buffer;
  thread_local std::size_t capacity = 0;
  if (capacity < doubles) {
    buffer = hwy::AllocateAligned<double>(doubles);
    capacity = doubles;
  }
  return buffer.get();
}
}  // namespace shadelab::detail
#endif

HWY_BEFORE_NAMESPACE();
namespace shadelab::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// sum_k weight[k] * tap(k) for the symmetric kernel (weight[k] == weight[10 - k]): taps at equal
// distance are added first, which moves half the work from the multiply units to the adders.
template <class V, class Tap>
HWY_INLINE V symmetric_sum(const V* weight, const Tap& tap) {
  V sum = hn::Mul(weight[kSsimRadius], tap(kSsimRadius));
  for (int k = 0; k < kSsimRadius; ++k)
    sum = hn::MulAdd(weight[k], hn::Add(tap(k), tap(kSsimTaps - 1 - k)), sum);
  return sum;
}

// C: the channels compared, a constant so that the taps' offsets are too.
template <int C>
void SsimBandC(const SsimBand& b) {
  const hn::ScalableTag<double> d;
  const hn::Rebind<float, decltype(d)> df;
  using V = hn::Vec<decltype(d)>;
  const int lanes = int(hn::Lanes(d));
  const int w = b.width, h = b.height, R = kSsimRadius, halo = R * C;
  const int row_values = w * C;
  // Whole pixels of whole vectors, so that a strip's SSIM values make whole map pixels.
  const int unit = lanes * C;
  const int strip = (kSsimStripValues + unit - 1) / unit * unit;
  const int padded_len = (strip + 2 * halo + lanes - 1) / lanes * lanes;
  double* scratch = ssim_scratch(std::size_t(kSsimFields) * kSsimRingRows * strip + 2 * padded_len + 2 * strip);
  double* ring = scratch;                                                   // [field][slot][strip]
  double* px = ring + std::size_t(kSsimFields) * kSsimRingRows * strip;     // [padded_len]
  double* py = px + padded_len;                                             // [padded_len]
  double* ssim_rows = py + padded_len;                                      // [2][strip], for the map
  auto ring_row = [&](int field, int v) {
    const int slot = ((v % kSsimRingRows) + kSsimRingRows) % kSsimRingRows;
    return ring + (std::size_t(field) * kSsimRingRows + slot) * strip;
  };
  V weight[kSsimTaps];
  for (int k = 0; k < kSsimTaps; ++k) weight[k] = hn::Set(d, b.weights[k]);
  const V c1 = hn::Set(d, kSsimC1), c2 = hn::Set(d, kSsimC2), two = hn::Set(d, 2.0);
  const bool contiguous = b.stride == C;

  for (int x0 = 0; x0 < row_values; x0 += strip) {
    // Values of this strip counted in the mean: skimage leaves out the filter radius at each
    // border, where the window is mirrored.
    const int sum_begin = std::max(0, halo - x0), sum_end = std::min(strip, row_values - halo - x0);
    const bool whole_strip_summed = sum_begin == 0 && sum_end == strip;

    // Horizontal pass of virtual row v (reflected into the image), values [x0, x0 + strip).
    auto horizontal = [&](int v) {
      const std::size_t row_start = std::size_t(ssim_reflect(v, h)) * w * b.stride;
      const float* ref = b.reference + row_start;
      const float* tst = b.test + row_start;
      // px[i] is value x0 - halo + i; only the first and last strips reach past the image.
      const int inside_begin = std::clamp(halo - x0, 0, padded_len);
      const int inside_end = std::clamp(row_values + halo - x0, 0, padded_len);
      auto gather = [&](int i) {
        const int value = x0 - halo + i;
        const int pixel = value >= 0 ? value / C : -((-value + C - 1) / C);
        const std::size_t at = std::size_t(ssim_reflect(pixel, w)) * b.stride + (value - pixel * C);
        px[i] = ref[at];
        py[i] = tst[at];
      };
      for (int i = 0; i < inside_begin; ++i) gather(i);
      int i = inside_begin;
      if (contiguous) {
        const float* ref_at = ref + std::ptrdiff_t(x0 - halo);
        const float* tst_at = tst + std::ptrdiff_t(x0 - halo);
        for (; i + lanes <= inside_end; i += lanes) {
          hn::StoreU(hn::PromoteTo(d, hn::LoadU(df, ref_at + i)), d, px + i);
          hn::StoreU(hn::PromoteTo(d, hn::LoadU(df, tst_at + i)), d, py + i);
        }
        for (; i < inside_end; ++i) px[i] = ref_at[i], py[i] = tst_at[i];
      } else {  // RGBA and the like: the values compared are not adjacent
        for (; i < inside_end; ++i) {
          const int value = x0 - halo + i;
          const std::size_t at = std::size_t(value / C) * b.stride + value % C;
          px[i] = ref[at];
          py[i] = tst[at];
        }
      }
      for (i = inside_end; i < padded_len; ++i) gather(i);
      {
        const int first_pixel = std::clamp(x0 - halo, 0, row_values - 1) / C;
        const int pixels = std::min(padded_len / C + 1, w - first_pixel);
        const std::size_t ahead = (std::size_t(ssim_reflect(v + kSsimPrefetchRows, h)) * w + first_pixel) * b.stride;
        const std::size_t span = std::size_t(pixels) * b.stride;
        for (std::size_t at = 0; at < span; at += 64 / sizeof(float)) {
          hwy::Prefetch(b.reference + ahead + at);
          hwy::Prefetch(b.test + ahead + at);
        }
      }
      double* out0 = ring_row(0, v);
      double* out1 = ring_row(1, v);
      double* out2 = ring_row(2, v);
      double* out3 = ring_row(3, v);
      for (int x = 0; x < strip; x += lanes) {
        const double* ax = px + x;
        const double* ay = py + x;
        const V xc = hn::LoadU(d, ax + R * C), yc = hn::LoadU(d, ay + R * C);
        V f0 = hn::Mul(weight[R], xc), f1 = hn::Mul(weight[R], yc);
        V f2 = hn::Mul(weight[R], hn::MulAdd(xc, xc, hn::Mul(yc, yc)));
        V f3 = hn::Mul(weight[R], hn::Mul(xc, yc));
        for (int k = 0; k < R; ++k) {
          const V x_near = hn::LoadU(d, ax + k * C), x_far = hn::LoadU(d, ax + (kSsimTaps - 1 - k) * C);
          const V y_near = hn::LoadU(d, ay + k * C), y_far = hn::LoadU(d, ay + (kSsimTaps - 1 - k) * C);
          f0 = hn::MulAdd(weight[k], hn::Add(x_near, x_far), f0);
          f1 = hn::MulAdd(weight[k], hn::Add(y_near, y_far), f1);
          const V squares =
              hn::MulAdd(x_near, x_near, hn::MulAdd(x_far, x_far, hn::MulAdd(y_near, y_near, hn::Mul(y_far, y_far))));
          f2 = hn::MulAdd(weight[k], squares, f2);
          f3 = hn::MulAdd(weight[k], hn::MulAdd(x_near, y_near, hn::Mul(x_far, y_far)), f3);
        }
        hn::Store(f0, d, out0 + x);
        hn::Store(f1, d, out1 + x);
        hn::Store(f2, d, out2 + x);
        hn::Store(f3, d, out3 + x);
      }
    };

    // SSIM from the four filtered moments.
    auto ssim_of = [&](const V* m) {
      const V ux = m[0], uy = m[1];
      const V ux_uy = hn::Mul(ux, uy);
      const V ux2_uy2 = hn::MulAdd(ux, ux, hn::Mul(uy, uy));
      const V vx_vy = hn::Sub(m[2], ux2_uy2);  // sigma_x² + sigma_y²
      const V vxy = hn::Sub(m[3], ux_uy);
      const V a1 = hn::MulAdd(two, ux_uy, c1), a2 = hn::MulAdd(two, vxy, c2);
      const V b1 = hn::Add(ux2_uy2, c1), b2 = hn::Add(vx_vy, c2);
      return hn::Div(hn::Mul(a1, a2), hn::Mul(b1, b2));
    };
    auto add_to_sum = [&](V s, int x, V& sum) {
      if (whole_strip_summed) {
        sum = hn::Add(sum, s);
      } else {
        const V index = hn::Iota(d, double(x));
        const auto keep = hn::And(hn::Ge(index, hn::Set(d, double(sum_begin))), hn::Lt(index, hn::Set(d, double(sum_end))));
        sum = hn::Add(sum, hn::IfThenElseZero(keep, s));
      }
    };
    auto write_map = [&](int y, const double* values) {
      float* out = b.map + std::size_t(y - b.y0) * w + x0 / C;
      const int pixels = std::min(strip, row_values - x0) / C;
      for (int p = 0; p < pixels; ++p) {
        double value = 0.0;
        for (int c = 0; c < C; ++c) value += values[p * C + c];
        out[p] = float(value / C);
      }
    };

    for (int v = b.y0 - R; v < b.y0 + R; ++v) horizontal(v);
    int y = b.y0;
    // Two output rows per step: their 12 ring rows are loaded once for both (22 loads before).
    for (; y + 1 < b.y1; y += 2) {
      horizontal(y + R);
      horizontal(y + R + 1);
      const double* rows[kSsimFields][kSsimRingRows];
      for (int k = 0; k < kSsimRingRows; ++k)
        for (int f = 0; f < kSsimFields; ++f) rows[f][k] = ring_row(f, y - R + k);
      V sum0 = hn::Zero(d), sum1 = hn::Zero(d);
      for (int x = 0; x < strip; x += lanes) {
        V m0[kSsimFields], m1[kSsimFields];
        for (int f = 0; f < kSsimFields; ++f) {
          V r[kSsimRingRows];
          for (int k = 0; k < kSsimRingRows; ++k) r[k] = hn::Load(d, rows[f][k] + x);
          V s0 = hn::Mul(weight[R], r[R]), s1 = hn::Mul(weight[R], r[R + 1]);
          for (int k = 0; k < R; ++k) {
            s0 = hn::MulAdd(weight[k], hn::Add(r[k], r[kSsimTaps - 1 - k]), s0);
            s1 = hn::MulAdd(weight[k], hn::Add(r[k + 1], r[kSsimTaps - k]), s1);
          }
          m0[f] = s0, m1[f] = s1;
        }
        const V q0 = ssim_of(m0), q1 = ssim_of(m1);
        if (b.map) hn::Store(q0, d, ssim_rows + x), hn::Store(q1, d, ssim_rows + strip + x);
        if (b.row_sums) add_to_sum(q0, x, sum0), add_to_sum(q1, x, sum1);
      }
      if (b.row_sums) {
        b.row_sums[y - b.y0] += hn::GetLane(hn::SumOfLanes(d, sum0));
        b.row_sums[y + 1 - b.y0] += hn::GetLane(hn::SumOfLanes(d, sum1));
      }
      if (b.map) write_map(y, ssim_rows), write_map(y + 1, ssim_rows + strip);
    }
    if (y < b.y1) {  // an odd band's last row
      horizontal(y + R);
      V sum = hn::Zero(d);
      for (int x = 0; x < strip; x += lanes) {
        V m[kSsimFields];
        for (int f = 0; f < kSsimFields; ++f)
          m[f] = symmetric_sum(weight, [&](int k) { return hn::Load(d, ring_row(f, y - R + k) + x); });
        const V q = ssim_of(m);
        if (b.map) hn::Store(q, d, ssim_rows + x);
        if (b.row_sums) add_to_sum(q, x, sum);
      }
      if (b.row_sums) b.row_sums[y - b.y0] += hn::GetLane(hn::SumOfLanes(d, sum));
      if (b.map) write_map(y, ssim_rows);
    }
  }
}

void SsimBandImpl(const SsimBand& b) {
  if (b.row_sums)
    for (int y = b.y0; y < b.y1; ++y) b.row_sums[y - b.y0] = 0.0;
  switch (b.channels) {
    case 1: SsimBandC<1>(b); break;
    case 2: SsimBandC<2>(b); break;
    default: SsimBandC<3>(b); break;
  }
}

}  // namespace shadelab::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace shadelab::detail {
HWY_EXPORT(SsimBandImpl);
void ssim_band(const SsimBand& band) { HWY_DYNAMIC_DISPATCH(SsimBandImpl)(band); }
}  // namespace shadelab::detail
#endif
