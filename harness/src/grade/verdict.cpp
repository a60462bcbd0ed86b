// A view's verdict from its metrics, and a check's from its views.
#include "shadelab/verdict.hpp"

#include <fmt/format.h>

#include <cmath>

#include "shadelab/metric_registry.hpp"
#include "shadelab/metrics.hpp"

namespace shadelab {

std::string broken_threshold(const Thresholds& t, const std::map<std::string, double>& m, Lang lang) {
  for (const MetricSpec& spec : metric_registry()) {
    const std::string_view label = lang == Lang::fr ? spec.label_fr : spec.label;
    const std::string name(spec.name);
    auto limit = t.limits.find(name);
    auto value = m.find(name);
    if (limit == t.limits.end() || value == m.end()) continue;
    if (spec.better == Better::higher && value->second < limit->second)
      return fmt::format("{} {:.4g} < {:.4g}", label, value->second, limit->second);
    if (spec.better == Better::lower && !(value->second <= limit->second))
      return fmt::format("{} {:.4g} > {:.4g}", label, value->second, limit->second);
  }
  return {};
}

Evaluation evaluate(const CheckSpec& check, const Image& reference, const Image& submission, bool want_flip,
                    Image* heatmap, Lang lang) {
  Evaluation e;
  const bool values = check.compare == "values";
  const double tolerance = check.require.tolerance;
  MetricInputs raw(reference, submission, tolerance, tolerance);
  // An image check measures what a display shows: sRGB, 8 bits, RGB; a values check the floats.
  Image ref8, sub8;
  if (!values) ref8 = display_srgb8(reference), sub8 = display_srgb8(submission);
  MetricInputs shown_storage(values ? reference : ref8, values ? submission : sub8, tolerance, tolerance);
  MetricInputs& shown = values ? raw : shown_storage;
  for (const MetricSpec& spec : metric_registry()) {
    if (spec.use == MetricUse::compare_only || (values && spec.display)) continue;
    const std::string name(spec.name);
    const bool wanted = spec.use == MetricUse::always || check.require.has(name) || check.expect.has(name) ||
                        (want_flip && spec.heatmap);
    if (!wanted) continue;
    double v = spec.compute(spec.raw ? raw : shown);
    // An error that is not finite (raw floats holding Inf) is as large as it gets, and comparable.
    if (!std::isfinite(v) && spec.better == Better::lower) v = 1e30;
    e.metrics[name] = v;
  }
  if (heatmap)
    *heatmap = apply_magma(shown.has_flip() ? shown.flip().error_map : abs_error_map(shown.reference(), shown.test()));
  const DifferenceStats& d = raw.difference();
  if (double(d.nan_count + d.inf_count) > check.require.nan_max) {
    e.status = Status::fail;
    e.reason = tr(lang, Msg::nonfinite_values, d.nan_count, d.inf_count);
    return e;
  }
  if (std::string s = broken_threshold(check.require, e.metrics, lang); !s.empty()) {
    e.status = Status::fail;
    e.reason = s;
  } else if (std::string w = broken_threshold(check.expect, e.metrics, lang); !w.empty()) {
    e.status = Status::warn;
    e.reason = w;
  }
  return e;
}

Status status_of(RenderOutcome o) {
  switch (o) {
    case RenderOutcome::ok: return Status::pass;
    case RenderOutcome::timeout: return Status::timeout;
    case RenderOutcome::crash: return Status::crash;
    default: return Status::fail;
  }
}

CheckVerdict summarize(const CheckSpec& check, const std::vector<ViewResult>& views, Lang lang) {
  CheckVerdict v;
  int passed = 0;
  // A failing check quotes its first failing view (against the threshold it failed), never a
  // view that only warned; a check that only warns quotes its first warning view.
  std::string first_failure, first_warning;
  for (const ViewResult& view : views) {
    v.status = worse(v.status, view.status);
    if (passes(view.status)) ++passed;
    std::string& slot = passes(view.status) ? first_warning : first_failure;
    if (view.status != Status::pass && slot.empty()) slot = fmt::format("{}: {}", view.name, view.message);
  }
  const std::string& first_problem = v.status == Status::warn ? first_warning : first_failure;
  const std::size_t n = views.size();
  v.points = n ? check.points * passed / double(n) : 0.0;
  if (v.status == Status::warn) {
    v.message = tr(lang, Msg::passes_close, first_problem);
  } else if (v.status != Status::pass) {
    v.message = tr(lang, Msg::views_fail, n - std::size_t(passed), n, first_problem);
  }
  return v;
}

}  // namespace shadelab
