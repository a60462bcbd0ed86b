// SSIM's separable Gaussian filtering of the moments (x, y, x² + y², xy), the vectors as wide as
// the CPU allows (Highway, compiled once per target in simd_targets.hpp). A row is filtered as
// its interleaved channel values (taps `channels` values apart), so every channel of a pixel is
// done in the same pass and the image rows are read by vector, not a value at a time.
// Horizontal passes of the last 11 rows live in a ring, so a band streams through cache and
// nothing image-sized is allocated; the vertical pass keeps its 4 sums in registers and turns
// them into SSIM at once.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "metrics/ssim_simd.cpp"
#include "metrics/simd_targets.hpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target
#include <hwy/highway.h>
#include <hwy/aligned_allocator.h>
#include <hwy/cache_control.h>

#include <algorithm>
#include <cstdint>

#include "metrics/ssim_kernel.hpp"

#ifndef SHADELAB_SSIM_SIMD_ONCE
#define SHADELAB_SSIM_SIMD_ONCE
namespace shadelab::detail {
// x, y, x² + y², xy: SSIM needs the two variances only as a sum, so four fields do for five.
inline constexpr int kSsimFields = 4;
// Values (not pixels) per column strip, rounded up to whole pixels of whole vectors: the ring
// (4 fields x 11 rows) stays in L1, and wider strips filter fewer halo columns twice.
inline constexpr int kSsimStripValues = 96;
inline constexpr int kSsimPrefetchRows = 4;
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

// Loads one vector of image values (float in memory) as the lane type of d.
template <class D>
HWY_INLINE hn::Vec<D> load_values(D d, const float* p) {
  if constexpr (sizeof(hn::TFromD<D>) == sizeof(float)) {
    return hn::LoadU(d, p);
  } else {
    return hn::PromoteTo(d, hn::LoadU(hn::Rebind<float, D>(), p));
  }
}

// Adds the lanes of v into the double accumulator(s) `sum` (float lanes are widened first, so
// the row sums are kept in double whatever the filtering precision).
template <class D, class VD>
HWY_INLINE void add_to_double(D d, hn::Vec<D> v, VD& sum) {
  if constexpr (sizeof(hn::TFromD<D>) == sizeof(double)) {
    (void)d;
    sum = hn::Add(sum, v);
  } else {
#if HWY_TARGET != HWY_SCALAR
    const hn::Repartition<double, D> dd;
    const hn::Half<D> dh;
    sum = hn::Add(sum, hn::PromoteTo(dd, hn::LowerHalf(dh, v)));
    sum = hn::Add(sum, hn::PromoteTo(dd, hn::UpperHalf(dh, v)));
#endif
  }
}

// kC: the channels compared, a constant so that the taps' offsets are too.
template <int kC, class D>
void SsimBandT(D d, const SsimBand& b) {
  using T = hn::TFromD<D>;
  using V = hn::Vec<D>;
  const hn::Repartition<double, D> dd;
  const int lanes = int(hn::Lanes(d));
  constexpr int C = kC;
  const int w = b.width, h = b.height, R = kSsimRadius, halo = R * C;
  const int row_values = w * C;
  // Whole pixels of whole vectors, so that a strip's SSIM values make whole map pixels.
  const int unit = lanes * C;
  const int strip = (kSsimStripValues + unit - 1) / unit * unit;
  const int padded_len = (strip + 2 * halo + lanes - 1) / lanes * lanes;
  const std::size_t scratch_values = std::size_t(kSsimFields) * (kSsimTaps * strip + padded_len) + strip;
  T* scratch = reinterpret_cast<T*>(ssim_scratch((scratch_values * sizeof(T) + sizeof(double) - 1) / sizeof(double)));
  T* ring = scratch;                                                  // [field][slot][strip]
  T* padded = ring + std::size_t(kSsimFields) * kSsimTaps * strip;    // [field][padded_len]
  T* ssim_row = padded + std::size_t(kSsimFields) * padded_len;
  V weight[kSsimTaps];
  for (int k = 0; k < kSsimTaps; ++k) weight[k] = hn::Set(d, T(b.weights[k]));
  const V c1 = hn::Set(d, T(kSsimC1)), c2 = hn::Set(d, T(kSsimC2)), two = hn::Set(d, T(2));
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
      T* px = padded;
      T* py = padded + padded_len;
      // padded[i] is value x0 - halo + i; only the first and last strips reach past the image.
      const int inside_begin = std::clamp(halo - x0, 0, padded_len);
      const int inside_end = std::clamp(row_values + halo - x0, 0, padded_len);
      auto gather = [&](int i) {
        const int value = x0 - halo + i;
        const int pixel = value >= 0 ? value / C : -((-value + C - 1) / C);
        const std::size_t at = std::size_t(ssim_reflect(pixel, w)) * b.stride + (value - pixel * C);
        px[i] = T(ref[at]);
        py[i] = T(tst[at]);
      };
      for (int i = 0; i < inside_begin; ++i) gather(i);
      int i = inside_begin;
      if (contiguous) {
        const float* ref_at = ref + std::ptrdiff_t(x0 - halo);
        const float* tst_at = tst + std::ptrdiff_t(x0 - halo);
        for (; i + lanes <= inside_end; i += lanes) {
          hn::StoreU(load_values(d, ref_at + i), d, px + i);
          hn::StoreU(load_values(d, tst_at + i), d, py + i);
        }
        for (; i < inside_end; ++i) px[i] = T(ref_at[i]), py[i] = T(tst_at[i]);
      } else {
        for (; i < inside_end; ++i) {
          const int value = x0 - halo + i;
          const std::size_t at = std::size_t(value / C) * b.stride + value % C;
          px[i] = T(ref[at]);
          py[i] = T(tst[at]);
        }
      }
      for (i = inside_end; i < padded_len; ++i) gather(i);
      // The strip walks down the image a few hundred bytes per row, a stride the hardware
      // prefetcher does not follow: ask for the rows a few ahead now.
      {
        const std::size_t ahead = std::size_t(ssim_reflect(v + kSsimPrefetchRows, h)) * w * b.stride +
                                  std::size_t(std::clamp(x0 - halo, 0, row_values - 1)) / C * b.stride;
        const std::size_t span = std::size_t(std::min(padded_len, row_values)) / C * b.stride;
        for (std::size_t at = 0; at < span; at += 64 / sizeof(float)) {
          hwy::Prefetch(b.reference + ahead + at);
          hwy::Prefetch(b.test + ahead + at);
        }
      }
      T* pxx_yy = padded + 2 * padded_len;
      T* pxy = padded + 3 * padded_len;
      for (int j = 0; j < padded_len; j += lanes) {
        const V x = hn::Load(d, px + j), y = hn::Load(d, py + j);
        hn::Store(hn::MulAdd(x, x, hn::Mul(y, y)), d, pxx_yy + j);
        hn::Store(hn::Mul(x, y), d, pxy + j);
      }
      const int slot = ((v % kSsimTaps) + kSsimTaps) % kSsimTaps;
      for (int f = 0; f < kSsimFields; ++f) {
        const T* in = padded + std::size_t(f) * padded_len;
        T* out = ring + (std::size_t(f) * kSsimTaps + slot) * strip;
        for (int x = 0; x < strip; x += lanes)
          hn::Store(symmetric_sum(weight, [&](int k) { return hn::LoadU(d, in + x + k * C); }), d, out + x);
      }
    };

    for (int v = b.y0 - R; v < b.y0 + R; ++v) horizontal(v);
    const T* rows[kSsimFields][kSsimTaps];
    for (int y = b.y0; y < b.y1; ++y) {
      horizontal(y + R);
      for (int k = 0; k < kSsimTaps; ++k) {
        const int slot = (((y + k - R) % kSsimTaps) + kSsimTaps) % kSsimTaps;
        for (int f = 0; f < kSsimFields; ++f) rows[f][k] = ring + (std::size_t(f) * kSsimTaps + slot) * strip;
      }
      auto sum = hn::Zero(dd);
      for (int x = 0; x < strip; x += lanes) {
        V m[kSsimFields];
        for (int f = 0; f < kSsimFields; ++f)
          m[f] = symmetric_sum(weight, [&](int k) { return hn::Load(d, rows[f][k] + x); });
        const V ux = m[0], uy = m[1];
        const V ux_uy = hn::Mul(ux, uy);
        const V ux2_uy2 = hn::MulAdd(ux, ux, hn::Mul(uy, uy));
        const V vx_vy = hn::Sub(m[2], ux2_uy2);  // sigma_x² + sigma_y²
        const V vxy = hn::Sub(m[3], ux_uy);
        const V a1 = hn::MulAdd(two, ux_uy, c1), a2 = hn::MulAdd(two, vxy, c2);
        const V b1 = hn::Add(ux2_uy2, c1), b2 = hn::Add(vx_vy, c2);
        const V s = hn::Div(hn::Mul(a1, a2), hn::Mul(b1, b2));
        if (b.map) hn::Store(s, d, ssim_row + x);
        if (b.row_sums) {
          if (whole_strip_summed) {
            add_to_double(d, s, sum);
          } else {
            const V index = hn::Iota(d, T(x));  // small integers: exact in float too
            const auto keep = hn::And(hn::Ge(index, hn::Set(d, T(sum_begin))), hn::Lt(index, hn::Set(d, T(sum_end))));
            add_to_double(d, hn::IfThenElseZero(keep, s), sum);
          }
        }
      }
      if (b.row_sums) b.row_sums[y - b.y0] += hn::GetLane(hn::SumOfLanes(dd, sum));
      if (b.map) {
        float* out = b.map + std::size_t(y - b.y0) * w + x0 / C;
        const int pixels = std::min(strip, row_values - x0) / C;
        for (int p = 0; p < pixels; ++p) {
          double value = 0.0;
          for (int c = 0; c < C; ++c) value += double(ssim_row[p * C + c]);
          out[p] = float(value / C);
        }
      }
    }
  }
}

void SsimBandImpl(const SsimBand& b) {
  if (b.row_sums)
    for (int y = b.y0; y < b.y1; ++y) b.row_sums[y - b.y0] = 0.0;
  const hn::ScalableTag<double> d;
  switch (b.channels) {
    case 1: SsimBandT<1>(d, b); break;
    case 2: SsimBandT<2>(d, b); break;
    default: SsimBandT<3>(d, b); break;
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
