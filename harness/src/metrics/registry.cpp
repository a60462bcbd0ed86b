// The metric table. Order matters: verdicts test thresholds in this order (the first broken
// one is the message), and the report lists metrics in it.
#include "shadelab/metric_registry.hpp"

#include <cmath>

namespace shadelab {

MetricInputs::MetricInputs(const Image& reference, const Image& test, double tolerance, double match_tolerance)
    : reference_(reference), test_(test), tolerance_(tolerance), match_tolerance_(match_tolerance) {}

const DifferenceStats& MetricInputs::difference() {
  if (!difference_) difference_ = difference_stats(reference_, test_, tolerance_);
  return *difference_;
}

const FlipResult& MetricInputs::flip() {
  if (!flip_) flip_ = shadelab::flip(reference_, test_);
  return *flip_;
}

std::string MetricSpec::threshold_key() const {
  return std::string(threshold) + (better == Better::higher ? "_min" : "_max");
}

namespace {

using B = Better;
using U = MetricUse;
using K = MetricKind;

// SSIM's 11x11 Gaussian window needs at least that many pixels: undefined (NaN) below.
double ssim_or_nan(MetricInputs& in) {
  const Image& r = in.reference();
  return r.width >= 11 && r.height >= 11 ? ssim(r, in.test()) : std::nan("");
}

const std::vector<MetricSpec> kMetrics = {
    {"ssim", "ssim", "SSIM", "SSIM", "SSIM", "SSIM", "Gaussian 11x11, sigma 1.5", B::higher, U::always, K::value, true, false,
     false, ssim_or_nan},
    {"psnr", "psnr", "PSNR", "PSNR", "PSNR (dB)", "PSNR", "data range 1", B::higher, U::always, K::decibel, false, false,
     false, [](MetricInputs& in) { return in.difference().psnr; }},
    {"rmse", "rmse", "RMSE", "RMSE", "RMSE", "", "over all channels", B::lower, U::always, K::value, false, false, false,
     [](MetricInputs& in) { return in.difference().rmse; }},
    {"max_abs", "max_abs", "max abs error", "erreur abs max", "max |Δ|", "max |Δ|", "largest channel difference", B::lower, U::always,
     K::value, false, false, false, [](MetricInputs& in) { return in.difference().max_abs; }},
    {"flip_mean", "flip_mean", "FLIP mean", "FLIP moyen", "FLIP mean", "FLIP", "LDR-FLIP, 67.02 ppd", B::lower,
     U::when_thresholded, K::value, true, false, true, [](MetricInputs& in) { return in.flip().mean; }},
    {"over_tolerance", "over_tolerance", "share of pixels over tolerance", "part des pixels hors tolérance", "over tolerance", "",
     "pixels with a channel off by more than the tolerance", B::lower, U::always, K::share, false, false, false,
     [](MetricInputs& in) { return in.difference().over_tolerance; }},
    {"neighbourhood_failure", "neighbourhood", "share of pixels with no match within 1 px", "part des pixels sans correspondance à 1 px près", "no match within 1 px", "",
     "pixels with no match within 1 px", B::lower, U::when_thresholded, K::share, true, false, false,
     [](MetricInputs& in) { return neighbourhood_failure(in.reference(), in.test(), 1, in.match_tolerance()); }},
    {"nan", "nan", "NaN count", "nombre de NaN", "NaN count", "NaN", "NaN values in the test image", B::lower, U::always, K::count,
     false, true, false, [](MetricInputs& in) { return double(in.difference().nan_count); }},
    {"inf", "inf", "Inf count", "nombre d'Inf", "Inf count", "", "Inf values in the test image", B::lower, U::always, K::count, false,
     true, false, [](MetricInputs& in) { return double(in.difference().inf_count); }},
    {"flip_median", "flip_median", "FLIP median", "FLIP médian", "FLIP median", "", "weighted", B::lower, U::compare_only, K::value,
     true, false, false, [](MetricInputs& in) { return in.flip().weighted_median; }},
    {"flip_q1", "flip_q1", "FLIP 1st quartile", "FLIP 1er quartile", "FLIP 1st quartile", "", "weighted", B::lower, U::compare_only,
     K::value, true, false, false, [](MetricInputs& in) { return in.flip().first_quartile; }},
    {"flip_q3", "flip_q3", "FLIP 3rd quartile", "FLIP 3e quartile", "FLIP 3rd quartile", "", "weighted", B::lower, U::compare_only,
     K::value, true, false, false, [](MetricInputs& in) { return in.flip().third_quartile; }},
    {"flip_min", "flip_min", "FLIP min", "FLIP min", "FLIP min", "", "", B::lower, U::compare_only, K::value, true, false, false,
     [](MetricInputs& in) { return in.flip().min; }},
    {"flip_max", "flip_max", "FLIP max", "FLIP max", "FLIP max", "", "", B::lower, U::compare_only, K::value, true, false, false,
     [](MetricInputs& in) { return in.flip().max; }},
};

}  // namespace

const std::vector<MetricSpec>& metric_registry() { return kMetrics; }

const MetricSpec* find_metric(std::string_view name) {
  for (const MetricSpec& m : kMetrics)
    if (m.name == name || m.threshold == name) return &m;
  return nullptr;
}

std::string threshold_keys() {
  std::string out;
  for (const MetricSpec& m : kMetrics)
    if (m.use != MetricUse::compare_only && !m.raw) out += (out.empty() ? "" : ", ") + m.threshold_key();
  return out;
}

std::string metric_names(bool (*pick)(const MetricSpec&)) {
  std::string out;
  for (const MetricSpec& m : kMetrics)
    if (!pick || pick(m)) out += (out.empty() ? "" : ", ") + std::string(m.name);
  return out;
}

}  // namespace shadelab
