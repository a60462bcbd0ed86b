// SSIM (Wang et al. 2004) written to reproduce scikit-image's structural_similarity with
// gaussian_weights=True, sigma=1.5, use_sample_covariance=False, data_range=1: the same
// truncated kernel, scipy.ndimage's 'reflect' borders and the same cropped mean. Written by hand
// (not via a library) because no C++ library on Debian computes SSIM with those exact conventions.
// The filtering itself is the SIMD kernel in ssim_simd.cpp; this file splits the work.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "metrics/checks.hpp"
#include "metrics/parallel_rows.hpp"
#include "metrics/ssim_kernel.hpp"
#include "shadelab/error.hpp"
#include "shadelab/metrics.hpp"

namespace shadelab {
namespace {

using detail::kSsimRadius;
using detail::kSsimTaps;
constexpr double kSigma = 1.5;

const std::array<double, kSsimTaps>& gaussian_weights() {
  static const std::array<double, kSsimTaps> weights = [] {
    std::array<double, kSsimTaps> w{};
    double sum = 0.0;
    for (int i = 0; i < kSsimTaps; ++i) {
      const double x = i - kSsimRadius;
      w[i] = std::exp(-0.5 / (kSigma * kSigma) * x * x);
      sum += w[i];
    }
    for (double& v : w) v /= sum;
    return w;
  }();
  return weights;
}

void require_ssim_input(const Image& reference, const Image& test, const char* metric) {
  detail::require_same_shape(reference, test, metric);
  if (reference.width < kSsimTaps || reference.height < kSsimTaps)
    throw InputError(fmt::format("{}: images of {}x{} are smaller than the {}x{} SSIM window", metric,
                                 reference.width, reference.height, kSsimTaps, kSsimTaps));
}

detail::SsimBand band_of(const Image& reference, const Image& test, int y0, int y1) {
  detail::SsimBand band;
  band.reference = reference.pixels.data();
  band.test = test.pixels.data();
  band.width = reference.width;
  band.height = reference.height;
  band.stride = reference.channels;
  band.channels = std::min(reference.channels, 3);
  band.y0 = y0;
  band.y1 = y1;
  band.weights = gaussian_weights().data();
  return band;
}

// Multiply-adds per row of one channel: four fields, eleven taps, two passes.
long work_per_row(int width, int channels) { return long(width) * channels * 4 * kSsimTaps * 2; }

}  // namespace

double ssim(const Image& reference, const Image& test) {
  require_ssim_input(reference, test, "ssim");
  const int channels = std::min(reference.channels, 3);
  const int w = reference.width, h = reference.height;
  // Per-row sums (all channels) added in row order afterwards: the result does not depend on the
  // thread split.
  std::vector<double> row_sums(std::size_t(h), 0.0);
  detail::parallel_rows(h, work_per_row(w, channels), [&](int y0, int y1) {
    detail::SsimBand band = band_of(reference, test, y0, y1);
    band.row_sums = &row_sums[std::size_t(y0)];
    detail::ssim_band(band);
  });
  // skimage ignores a band of the filter radius around the border, where the window is mirrored;
  // the mean over channels of each channel's mean is the mean over all their values.
  const double cropped_values = double(w - 2 * kSsimRadius) * double(h - 2 * kSsimRadius) * channels;
  double sum = 0.0;
  for (int y = kSsimRadius; y < h - kSsimRadius; ++y) sum += row_sums[std::size_t(y)];
  return sum / cropped_values;
}

Image ssim_map(const Image& reference, const Image& test) {
  require_ssim_input(reference, test, "ssim_map");
  const int channels = std::min(reference.channels, 3);
  const int w = reference.width, h = reference.height;
  Image out(w, h, 1, 0.0f);
  detail::parallel_rows(h, work_per_row(w, channels), [&](int y0, int y1) {
    detail::SsimBand band = band_of(reference, test, y0, y1);
    band.map = &out.pixels[std::size_t(y0) * w];
    detail::ssim_band(band);
  });
  return out;
}

}  // namespace shadelab
