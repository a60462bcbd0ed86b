// The SSIM filter kernel (ssim_simd.cpp), shared by ssim() and ssim_map() (ssim.cpp).
#pragma once

namespace shadelab::detail {

inline constexpr int kSsimRadius = 5;                   // round(3.5 * 1.5), as scipy.ndimage
inline constexpr int kSsimTaps = 2 * kSsimRadius + 1;   // 11

// One band of output rows [y0, y1), all `channels` channels at once: a row is filtered as its
// interleaved values (taps `channels` values apart), so no channel is gathered on its own.
struct SsimBand {
  const float* reference = nullptr;  // interleaved pixels, `stride` floats each
  const float* test = nullptr;
  int width = 0, height = 0, stride = 0, channels = 0;  // channels 0 .. channels - 1 are compared
  int y0 = 0, y1 = 0;
  const double* weights = nullptr;   // kSsimTaps normalised Gaussian taps
  double* row_sums = nullptr;        // if set: [y - y0] = sum of SSIM over x in [radius, width - radius), all channels
  float* map = nullptr;              // if set: [(y - y0) * width + x] = SSIM averaged over the channels
};

void ssim_band(const SsimBand& band);

}  // namespace shadelab::detail
