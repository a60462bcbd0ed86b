// bench: every technique of a [[bench]] timed (warm-up, repetitions, glFinish-bounded, GL timer
// queries where GL has them) and compared with a ground truth; the Pareto front of time
// against error; a submission's technique placed on the reference's curve.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "shadelab/error.hpp"
#include "shadelab/image.hpp"
#include "shadelab/metrics.hpp"
#include "shadelab/study.hpp"

namespace shadelab {
namespace fs = std::filesystem;

TimeSummary summarize_times(std::vector<double> ms) {
  TimeSummary t;
  if (ms.empty()) return t;
  std::sort(ms.begin(), ms.end());
  // Linear interpolation between order statistics (numpy's default percentile).
  auto at = [&](double q) {
    double pos = q * double(ms.size() - 1);
    std::size_t lo = std::size_t(std::floor(pos)), hi = std::min(lo + 1, ms.size() - 1);
    return ms[lo] + (ms[hi] - ms[lo]) * (pos - double(lo));
  };
  t.samples = int(ms.size());
  t.median = at(0.5);
  t.p25 = at(0.25);
  t.p75 = at(0.75);
  t.min = ms.front();
  t.max = ms.back();
  return t;
}

double BenchPoint::error(const std::string& metric) const {
  if (metric == "rmse") return rmse;
  if (metric == "max_abs") return max_abs;
  return flip_mean;
}

void mark_pareto_front(std::vector<BenchPoint>& points, const std::string& metric) {
  auto usable = [&](const BenchPoint& p) {
    return p.outcome == "ok" && p.frame_ms.samples > 0 && std::isfinite(p.error(metric));
  };
  for (auto& p : points) {
    p.pareto = usable(p);
    if (!p.pareto) continue;
    for (const auto& q : points) {
      if (&q == &p || !usable(q)) continue;
      double pt = p.frame_ms.median, qt = q.frame_ms.median, pe = p.error(metric), qe = q.error(metric);
      if (qt <= pt && qe <= pe && (qt < pt || qe < pe)) {
        p.pareto = false;
        break;
      }
    }
  }
}

namespace {

std::vector<double> numbers(const nlohmann::json& stats, const char* key) {
  std::vector<double> out;
  if (stats.contains(key) && stats[key].is_array())
    for (auto& v : stats[key]) out.push_back(v.get<double>());
  return out;
}

nlohmann::json define_value(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e9) return nlohmann::json(static_cast<long long>(v));
  return nlohmann::json(v);
}

// The view (and, for a define sweep, the defines) of a technique at one value of its sweep.
ViewInstance point_view(const Lab& lab, const BenchSpec& bench, const BenchTechnique& t, double value) {
  ViewInstance view = view_instance(lab, bench.view, bench.params);
  for (auto& [k, v] : t.step.params.items()) view.uniforms[k] = v;
  if (t.sweep_kind == "polar_deg")
    view = tilted(view, lab.random_views ? lab.random_views->axis : glm::vec3(0, 0, 1), float(value));
  else if (t.sweep_kind == "uniform")
    view.uniforms[t.sweep_name] = value;
  return view;
}

void measure(BenchPoint& p, const Image& truth_srgb, const RenderResult& r) {
  DifferenceStats raw = difference_stats(r.image, r.image);
  p.nan_count = raw.nan_count;
  p.inf_count = raw.inf_count;
  Image srgb = display_srgb8(r.image);
  DifferenceStats d = difference_stats(truth_srgb, srgb);
  p.rmse = d.rmse;
  p.max_abs = d.max_abs;
  p.flip_mean = flip(truth_srgb, srgb).mean;
  p.frame_ms = summarize_times(numbers(r.stats, "frame_ms"));
  p.gpu_ms = summarize_times(numbers(r.stats, "gpu_ms"));
}

// y at x on the polyline through (xs, ys) sorted by x, in log-log space; none outside its range.
std::optional<double> interpolate_log(std::vector<std::pair<double, double>> xy, double x) {
  xy.erase(std::remove_if(xy.begin(), xy.end(),
                          [](auto& p) { return !(p.first > 0 && p.second > 0 && std::isfinite(p.first)); }),
           xy.end());
  if (xy.size() < 2 || !(x > 0)) return std::nullopt;
  std::sort(xy.begin(), xy.end());
  if (x < xy.front().first || x > xy.back().first) return std::nullopt;
  for (std::size_t i = 1; i < xy.size(); ++i)
    if (x <= xy[i].first) {
      double x0 = std::log(xy[i - 1].first), x1 = std::log(xy[i].first);
      double y0 = std::log(xy[i - 1].second), y1 = std::log(xy[i].second);
      double w = x1 > x0 ? (std::log(x) - x0) / (x1 - x0) : 0.0;
      return std::exp(y0 + w * (y1 - y0));
    }
  return std::nullopt;
}

}  // namespace

BenchResult run_bench(ReferenceRenders& reference, RenderWorker& timing_worker, const BenchSpec& bench,
                      const BenchOptions& options, SharedRenderStats& stats) {
  const Lab& lab = reference.lab();
  BenchResult out;
  out.name = bench.name;
  out.title = bench.title;
  out.view = bench.view;
  out.metric = bench.metric;
  out.truth_label = bench.truth.label.empty() ? "ground truth" : bench.truth.label;
  out.resolution = options.resolution ? *options.resolution : bench.resolution ? *bench.resolution : lab.resolution;
  out.warmup = options.warmup.value_or(bench.warmup);
  out.repeats = options.repeats.value_or(bench.repeats);

  std::map<std::string, Image> truths;  // by the truth job: sweeps of the define share one
  auto truth_at = [&](const ViewInstance& technique_view) -> const Image& {
    ViewInstance view = technique_view;
    for (auto& [k, v] : bench.truth.params.items()) view.uniforms[k] = v;
    RenderJob job = reference.job(bench.program, bench.truth.defines, view, bench.truth.variants, out.resolution);
    std::string key = job.to_json().dump();
    auto it = truths.find(key);
    if (it == truths.end()) {
      RenderResult r = reference.render_or_throw(job, fmt::format("lab {} bench '{}' truth", lab.name, bench.name));
      it = truths.emplace(key, display_srgb8(r.image)).first;
    }
    return it->second;
  };
  auto timed = [&](RenderJob job) {
    job.timing_warmup = out.warmup;
    job.timing_repeats = out.repeats;
    return job;
  };

  for (const BenchTechnique& t : bench.techniques) {
    std::vector<double> values = t.sweep_kind.empty() ? std::vector<double>{0.0} : t.values;
    for (double value : values) {
      BenchPoint p;
      p.technique = t.step.label;
      p.sweep_kind = t.sweep_kind;
      p.sweep_name = t.sweep_name;
      p.value = value;
      p.defines = t.step.defines;
      if (t.sweep_kind == "define") p.defines[t.sweep_name] = define_value(value);
      ViewInstance view = point_view(lab, bench, t, value);
      const Image& truth = truth_at(view);
      RenderJob job = timed(reference.job(bench.program, p.defines, view, t.step.variants, out.resolution));
      RenderResult r = timed_render(timing_worker, job, stats);
      if (r.outcome != RenderOutcome::ok)
        throw_reference_failure(r, fmt::format("lab {} bench '{}' technique '{}'", lab.name, bench.name, p.technique));
      measure(p, truth, r);
      out.points.push_back(std::move(p));
    }
    if (options.submission_dir.empty() || t.exercise.empty() || !options.submission_worker) continue;
    // The submission's file for this exercise, the reference's for the others, at the sweep's
    // first value for scene axes; a define sweep is the reference's own knob and is left out.
    BenchPoint p;
    p.technique = t.step.label;
    p.source = "submission";
    p.defines = t.step.defines;
    double value = t.sweep_kind.empty() || t.sweep_kind == "define" ? 0.0 : t.values.front();
    if (t.sweep_kind != "define") {
      p.sweep_kind = t.sweep_kind;
      p.sweep_name = t.sweep_name;
      p.value = value;
    }
    BenchTechnique unswept = t;
    if (t.sweep_kind == "define") unswept.sweep_kind.clear();
    ViewInstance view = point_view(lab, bench, unswept, value);
    const Image& truth = truth_at(view);
    RenderJob job = timed(make_render_job(lab, reference.reference_dir(), options.submission_dir, bench.program,
                                          p.defines, view, t.exercise, t.step.variants, out.resolution));
    RenderResult r = timed_render(*options.submission_worker, job, stats);
    if (r.outcome != RenderOutcome::ok) {
      p.outcome = to_string(r.outcome);
      p.message = r.message;
    } else {
      measure(p, truth, r);
      BenchComparison c;
      c.technique = t.step.label;
      c.submission_ms = p.frame_ms.median;
      c.submission_error = p.error(bench.metric);
      // The reference's curve: the swept technique whose variants stand in for this exercise
      // (the reference's POM with a fixed layer count), else this technique's own points.
      std::string series = t.step.label;
      for (const BenchTechnique& u : bench.techniques)
        if (!u.sweep_kind.empty())
          for (const std::string& v : u.step.variants)
            if (const VariantSpec* spec = lab.find_variant(v); spec && spec->exercise == t.exercise) series = u.step.label;
      c.technique = t.step.label + " (against " + series + ")";
      std::vector<std::pair<double, double>> time_error, error_time;
      for (const BenchPoint& q : out.points)
        if (q.source == "reference" && q.technique == series) {
          time_error.emplace_back(q.frame_ms.median, q.error(bench.metric));
          error_time.emplace_back(q.error(bench.metric), q.frame_ms.median);
        }
      c.reference_error_at_equal_time = interpolate_log(time_error, c.submission_ms);
      c.reference_ms_at_equal_error = interpolate_log(error_time, c.submission_error);
      out.comparisons.push_back(c);
    }
    out.points.push_back(std::move(p));
  }
  mark_pareto_front(out.points, bench.metric);
  return out;
}

namespace {

nlohmann::json time_json(const TimeSummary& t) {
  if (t.samples == 0) return nullptr;
  return {{"samples", t.samples}, {"median", t.median}, {"p25", t.p25}, {"p75", t.p75}, {"min", t.min}, {"max", t.max}};
}
nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }
nlohmann::json finite_json(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::string parameter_text(const BenchPoint& p) {
  if (p.sweep_kind.empty()) return p.source == "submission" ? "(submission)" : "-";
  std::string v = fmt::format("{:g}", p.value);
  std::string s = p.sweep_kind == "polar_deg" ? "angle=" + v + "°" : p.sweep_name + "=" + v;
  return p.source == "submission" ? s + " (submission)" : s;
}

}  // namespace

nlohmann::json bench_to_json(const std::string& lab, const std::vector<BenchResult>& benches, const nlohmann::json& run,
                             const std::string& submission) {
  nlohmann::json out = {{"schema", "shadelab.bench/1"}, {"lab", lab}, {"run", run}, {"benches", nlohmann::json::array()}};
  out["submission"] = submission.empty() ? nlohmann::json() : nlohmann::json(submission);
  for (const BenchResult& b : benches) {
    nlohmann::json jb = {{"name", b.name},
                         {"title", b.title},
                         {"view", b.view},
                         {"metric", b.metric},
                         {"truth", b.truth_label},
                         {"resolution", b.resolution},
                         {"warmup", b.warmup},
                         {"repeats", b.repeats},
                         {"points", nlohmann::json::array()},
                         {"pareto_front", nlohmann::json::array()},
                         {"comparisons", nlohmann::json::array()}};
    for (std::size_t i = 0; i < b.points.size(); ++i) {
      const BenchPoint& p = b.points[i];
      nlohmann::json jp = {{"technique", p.technique},
                           {"source", p.source},
                           {"parameter", p.sweep_kind.empty() ? nlohmann::json() : nlohmann::json(p.sweep_kind == "polar_deg" ? "polar_deg" : p.sweep_name)},
                           {"parameter_kind", p.sweep_kind.empty() ? nlohmann::json() : nlohmann::json(p.sweep_kind)},
                           {"value", p.sweep_kind.empty() ? nlohmann::json() : nlohmann::json(p.value)},
                           {"defines", p.defines},
                           {"outcome", p.outcome},
                           {"frame_ms", time_json(p.frame_ms)},
                           {"gpu_ms", time_json(p.gpu_ms)},
                           {"error", {{"flip_mean", finite_json(p.flip_mean)}, {"rmse", finite_json(p.rmse)}, {"max_abs", finite_json(p.max_abs)}}},
                           {"nan_count", p.nan_count},
                           {"inf_count", p.inf_count},
                           {"pareto", p.pareto}};
      if (!p.message.empty()) jp["message"] = p.message;
      jb["points"].push_back(jp);
      if (p.pareto) jb["pareto_front"].push_back(i);
    }
    for (const BenchComparison& c : b.comparisons)
      jb["comparisons"].push_back({{"technique", c.technique},
                                   {"submission_ms", c.submission_ms},
                                   {"submission_error", c.submission_error},
                                   {"reference_error_at_equal_time", optional_json(c.reference_error_at_equal_time)},
                                   {"reference_ms_at_equal_error", optional_json(c.reference_ms_at_equal_error)}});
    out["benches"].push_back(jb);
  }
  return out;
}

std::string bench_to_csv(const std::string& lab, const std::vector<BenchResult>& benches) {
  auto quote = [](const std::string& s) {
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string out =
      "lab,bench,technique,source,parameter,value,outcome,frame_ms_median,frame_ms_p25,frame_ms_p75,gpu_ms_median,"
      "flip_mean,rmse,max_abs,nan_count,pareto\n";
  for (const BenchResult& b : benches)
    for (const BenchPoint& p : b.points) {
      bool ok = p.outcome == "ok";
      out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", quote(lab), quote(b.name),
                         quote(p.technique), p.source,
                         quote(p.sweep_kind == "polar_deg" ? "polar_deg" : p.sweep_name),
                         p.sweep_kind.empty() ? "" : fmt::format("{:g}", p.value), p.outcome,
                         ok ? fmt::format("{:.4f}", p.frame_ms.median) : "", ok ? fmt::format("{:.4f}", p.frame_ms.p25) : "",
                         ok ? fmt::format("{:.4f}", p.frame_ms.p75) : "",
                         ok && p.gpu_ms.samples ? fmt::format("{:.4f}", p.gpu_ms.median) : "",
                         ok ? fmt::format("{:.6f}", p.flip_mean) : "", ok ? fmt::format("{:.6f}", p.rmse) : "",
                         ok ? fmt::format("{:.6f}", p.max_abs) : "", p.nan_count, p.pareto ? 1 : 0);
    }
  return out;
}

std::string bench_table(const BenchResult& b) {
  std::string out = fmt::format("{} — {}\n  view {}, {}x{}, {} warm-up + {} timed frames each; error against {}; "
                                "* = Pareto front on (time, {})\n",
                                b.name, b.title, b.view, b.resolution[0], b.resolution[1], b.warmup, b.repeats,
                                b.truth_label, b.metric);
  out += fmt::format("  {:1} {:<34} {:<22} {:>9} {:>17} {:>9} {:>8} {:>8} {:>8} {:>5}\n", "", "technique", "parameter",
                     "ms median", "p25–p75", "GL ms", "FLIP", "RMSE", "max|Δ|", "NaN");
  for (const BenchPoint& p : b.points) {
    if (p.outcome != "ok") {
      out += fmt::format("    {:<34} {:<22} {}: {}\n", p.technique, parameter_text(p), p.outcome, p.message);
      continue;
    }
    out += fmt::format("  {:1} {:<34} {:<22} {:>9.3f} {:>8.3f}–{:<8.3f} {:>9} {:>8.4f} {:>8.4f} {:>8.4f} {:>5}\n",
                       p.pareto ? "*" : "", p.technique, parameter_text(p), p.frame_ms.median, p.frame_ms.p25,
                       p.frame_ms.p75, p.gpu_ms.samples ? fmt::format("{:.3f}", p.gpu_ms.median) : "-", p.flip_mean,
                       p.rmse, p.max_abs, p.nan_count + p.inf_count);
  }
  for (const BenchComparison& c : b.comparisons) {
    out += fmt::format("  submission's {}: {:.3f} ms, {} {:.4f}; the reference at equal time: {}, at equal error: {}\n",
                       c.technique, c.submission_ms, b.metric, c.submission_error,
                       c.reference_error_at_equal_time ? fmt::format("{} {:.4f}", b.metric, *c.reference_error_at_equal_time)
                                                       : "outside its timed range",
                       c.reference_ms_at_equal_error ? fmt::format("{:.3f} ms", *c.reference_ms_at_equal_error)
                                                     : "outside its error range");
  }
  return out;
}

}  // namespace shadelab
