// stress: an exercise's float result against the same formula in double precision, over the
// extreme inputs of lab.toml's [[stress]]; NaN/Inf counts and the first value that breaks down.
#include "shadelab/stress.hpp"

#include <fmt/format.h>

#include <cmath>

#include "shadelab/error.hpp"
#include "shadelab/views.hpp"

namespace shadelab {
namespace fs = std::filesystem;

StressPoint measure_stress(const Image& img, const StressSpec& s) {
  StressPoint p;
  if (img.channels < 4) throw InternalError("a stress render needs four channels");
  for (std::size_t i = 0; i + 3 < img.pixels.size(); i += 4)
    for (int c = 0; c < 2; ++c) {
      double f = img.pixels[i + c], d = img.pixels[i + c + 2];
      if (std::isnan(f)) {
        ++p.nan_count;
        continue;
      }
      if (std::isinf(f)) {
        ++p.inf_count;
        continue;
      }
      p.max_abs = std::max(p.max_abs, std::abs(f));
      if (!std::isfinite(d)) continue;  // the exact value itself is undefined there (0 / 0)
      double e = std::abs(f - d);
      if (s.period) e = std::min(std::fmod(e, *s.period), *s.period - std::fmod(e, *s.period));
      p.max_error = std::max(p.max_error, e);
    }
  if (p.nan_count + p.inf_count > 0)
    p.breakdown = fmt::format("{} NaN, {} Inf", p.nan_count, p.inf_count);
  else if (s.finite_max && p.max_abs > *s.finite_max)
    p.breakdown = fmt::format("|value| {:.4g} > {:g}", p.max_abs, *s.finite_max);
  else if (p.max_error > s.bound)
    p.breakdown = fmt::format("error {:.3g} > {:g}", p.max_error, s.bound);
  return p;
}

StressResult run_stress(ReferenceRenders& reference, const StressSpec& s, const fs::path& submission_dir,
                        RenderWorker* submission_worker) {
  const Lab& lab = reference.lab();
  StressResult out;
  out.name = s.name;
  out.title = s.title;
  out.explain = s.explain;
  out.exercise = s.exercise;
  out.bound = s.bound;
  out.finite_max = s.finite_max;
  const bool submission = !submission_dir.empty() && submission_worker;
  if (submission) out.source = "submission";
  const std::array<int, 2> res = s.resolution.value_or(std::array<int, 2>{16, 16});
  for (const StressInput& in : s.inputs) {
    StressInputResult r{in.label, in.kind, in.name, {}, std::nullopt};
    for (double value : in.values) {
      ViewInstance view = stress_view(lab, s, in, value);
      nlohmann::json defines = s.defines;
      if (in.kind == "define") defines[in.name] = value;
      RenderResult rr;
      if (submission) {
        rr = submission_worker->render(make_render_job(lab, reference.reference_dir(), submission_dir, s.program,
                                                       defines, view, s.exercise, {}, res));
      } else {
        rr = reference.render_or_throw(reference.job(s.program, defines, view, {}, res),
                                       fmt::format("lab {} stress '{}'", lab.name, s.name));
      }
      StressPoint p;
      if (rr.outcome != RenderOutcome::ok) {
        p.outcome = to_string(rr.outcome);
        p.message = rr.message;
        p.breakdown = "no image (" + p.outcome + ")";
      } else {
        p = measure_stress(rr.image, s);
      }
      p.value = value;
      if (!p.breakdown.empty() && !r.first_breakdown) r.first_breakdown = value;
      r.points.push_back(p);
    }
    out.inputs.push_back(std::move(r));
  }
  return out;
}

namespace {
nlohmann::json finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
}  // namespace

nlohmann::json stress_to_json(const std::string& lab, const std::vector<StressResult>& results, const nlohmann::json& run,
                              const std::string& submission) {
  nlohmann::json out = {{"schema", "shadelab.stress/1"}, {"lab", lab}, {"run", run}, {"stresses", nlohmann::json::array()}};
  out["submission"] = submission.empty() ? nlohmann::json() : nlohmann::json(submission);
  for (const StressResult& s : results) {
    nlohmann::json js = {{"name", s.name},   {"title", s.title}, {"explain", s.explain},
                         {"exercise", s.exercise}, {"source", s.source},
                         {"bound", s.bound}, {"finite_max", s.finite_max ? nlohmann::json(*s.finite_max) : nlohmann::json()},
                         {"inputs", nlohmann::json::array()}};
    for (const StressInputResult& in : s.inputs) {
      nlohmann::json ji = {{"label", in.label}, {"kind", in.kind}, {"name", in.name},
                           {"first_breakdown", in.first_breakdown ? nlohmann::json(*in.first_breakdown) : nlohmann::json()},
                           {"points", nlohmann::json::array()}};
      for (const StressPoint& p : in.points) {
        nlohmann::json jp = {{"value", p.value},         {"outcome", p.outcome},     {"nan_count", p.nan_count},
                             {"inf_count", p.inf_count}, {"max_error", finite(p.max_error)}, {"max_abs", finite(p.max_abs)},
                             {"breakdown", p.breakdown.empty() ? nlohmann::json() : nlohmann::json(p.breakdown)}};
        if (!p.message.empty()) jp["message"] = p.message;
        ji["points"].push_back(jp);
      }
      js["inputs"].push_back(ji);
    }
    out["stresses"].push_back(js);
  }
  return out;
}

std::string stress_table(const StressResult& s) {
  std::string out = fmt::format("{} — {} (exercise {}, {}; breakdown: NaN/Inf{}, or error > {:g})\n", s.name, s.title,
                                s.exercise, s.source,
                                s.finite_max ? fmt::format(", |value| > {:g}", *s.finite_max) : std::string(), s.bound);
  for (const StressInputResult& in : s.inputs) {
    out += fmt::format("  {}: first breakdown {}\n", in.label,
                       in.first_breakdown ? fmt::format("at {:g}", *in.first_breakdown) : std::string("none"));
    out += fmt::format("    {:>12} {:>6} {:>6} {:>12} {:>12}  {}\n", "value", "NaN", "Inf", "max error", "max |value|",
                       "breakdown");
    for (const StressPoint& p : in.points)
      out += fmt::format("    {:>12g} {:>6} {:>6} {:>12.4g} {:>12.4g}  {}\n", p.value, p.nan_count, p.inf_count,
                         p.max_error, p.max_abs, p.breakdown.empty() ? "-" : p.breakdown);
  }
  return out;
}

}  // namespace shadelab
