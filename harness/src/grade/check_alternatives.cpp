// A check's comparisons with renders other than the reference's: the known mistake a failing
// submission looks like (diagnosis), and the accepted variants a correct one may match.
#include "grade/check_run.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <iterator>
#include <future>
#include <limits>
#include "shadelab/diagnose.hpp"
#include "shadelab/error.hpp"
#include "shadelab/image.hpp"
#include "shadelab/text.hpp"
#include "shadelab/util.hpp"
#include "shadelab/verdict.hpp"

namespace shadelab::grading {
namespace fs = std::filesystem;

// How close the submission's image is to `other` (a mistake's or a variant's render): nullopt
// when it breaks the check's `require` thresholds, else the worst-view closeness (SSIM, or minus
// the max |error| for probes). Non-finite values where both have one count as equal: a mistake
// that divides by zero matches a submission that does the same.
std::optional<double> CheckRun::closeness(const Image& other, const Image& submission) const {
  Image a = other, b = submission;
  align_nonfinite(a, b);
  CheckSpec relaxed = check_;
  relaxed.expect = Thresholds{};
  relaxed.require.nan_max = std::numeric_limits<double>::infinity();
  Evaluation e = evaluate(relaxed, a, b);
  if (e.status == Status::fail) return std::nullopt;
  if (check_.compare == "values") return -e.metrics.at("max_abs");
  return e.metrics.at("ssim");
}

// The known mistake of the lab this failing submission looks like. Its renders are the
// reference's with the mistake's file for its exercise, cached like the reference's.
CheckDiagnosis CheckRun::diagnose_failure(const CheckResult& result, const std::vector<RenderResult>& submissions) {
  auto t0 = Clock::now();
  std::vector<std::string> called;
  if (check_.exercise == "all") {  // a whole program: only the exercises it calls can be the culprit
    RenderJob job = submission_job(views_[0]);
    job.calls_only = true;
    const RenderResult r = c_.submission_worker.render(job);
    if (r.outcome == RenderOutcome::ok && r.stats.contains("exercises_called"))
      for (const auto& f : r.stats["exercises_called"]) called.push_back(f.get<std::string>());
  }
  std::vector<const MistakeSpec*> candidates = diagnosis_candidates(c_.lab, check_, called);
  // The failing views first: most candidates miss there, before any other view is rendered.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < result.views.size(); ++i)
    if (!passes(result.views[i].status)) order.push_back(i);
  for (std::size_t i = 0; i < result.views.size(); ++i)
    if (passes(result.views[i].status)) order.push_back(i);
  Diagnosis d = diagnose(candidates, order, [&](const MistakeSpec& m, std::size_t i) {
    RenderJob job = c_.reference.job(check_.program, check_.defines, views_[i], {}, res_);
    const ExerciseSpec* e = c_.lab.find_exercise(m.exercise);
    job.exercise_files[e->file] = {m.file.string(), m.file.parent_path().string(), true};
    RenderResult r = c_.reference.render_or_throw(
        job, fmt::format("lab {} mistake {} (check {}, view {})", c_.lab.name, m.name, check_.name, views_[i].name));
    return closeness(r.image, submissions[i].image);
  });
  CheckDiagnosis out;
  if (d.mistake) out = {d.mistake->name, d.mistake->exercise, d.mistake->text, 0, 0};
  out.compared = int(d.compared);
  out.ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return out;
}

// A check that does not pass against the reference but passes every view against one of its
// accepted variants (as correct, written another way: the lab text's triplanar planes) passes.
void CheckRun::accept_variant(CheckResult& result, const std::vector<RenderResult>& submissions) {
  for (const std::string& name : check_.accept) {
    std::vector<ViewResult> views = result.views;
    bool all = true;
    for (std::size_t i = 0; i < views.size() && all; ++i) {
      RenderResult r = c_.reference.render_or_throw(
          c_.reference.job(check_.program, check_.defines, views_[i], {name}, res_),
          fmt::format("lab {} variant {} (check {}, view {})", c_.lab.name, name, check_.name, views_[i].name));
      Evaluation e = evaluate(check_, r.image, submissions[i].image, false, nullptr, c_.lab.lang);
      all = passes(e.status);
      views[i].status = e.status;
      views[i].message = e.reason;
      views[i].metrics = e.metrics;
    }
    if (!all) continue;
    CheckVerdict verdict = summarize(check_, views, c_.lab.lang);
    result.views = views;
    result.status = verdict.status;
    result.points = verdict.points;
    const VariantSpec* v = c_.lab.find_variant(name);
    result.accepted_variant = name;
    result.message = tr(c_.lab.lang, Msg::accepted_as, v && !v->text.empty() ? v->text : name,
                        verdict.message.empty() ? "" : "; " + verdict.message);
    return;
  }
}

}  // namespace shadelab::grading
