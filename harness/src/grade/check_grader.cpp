// One check: render every view of the submission and the reference side by side, judge each
// view, sum the check up. A hung program costs one timeout per grade, not one per check.
#include "grade/check_grader.hpp"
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
#include "shadelab/stress.hpp"
#include "shadelab/text.hpp"
#include "shadelab/thread_pool.hpp"
#include "shadelab/util.hpp"
#include "shadelab/verdict.hpp"

namespace shadelab::grading {
namespace fs = std::filesystem;

namespace {

// True when every pixel holds the clear colour: the reference drew nothing in this view.
bool draws_nothing(const Image& image, const glm::vec4& clear) {
  if (image.channels != 4 || image.pixels.empty()) return false;
  for (std::size_t i = 0; i < image.pixels.size(); i += 4)
    if (image.pixels[i] != clear.r || image.pixels[i + 1] != clear.g || image.pixels[i + 2] != clear.b ||
        image.pixels[i + 3] != clear.a)
      return false;
  return true;
}

}  // namespace

ViewResult unrendered_view(const std::string& name, Status status, const std::string& message) {
  ViewResult v;
  v.name = name;
  v.status = status;
  v.message = message;
  return v;
}

CheckRun::CheckRun(LabContext& c, const CheckSpec& check)
    : c_(c),
      check_(check),
      res_(check.resolution.value_or(c.lab.resolution)),
      views_(expand_views(c.lab, check, c.options.seed)) {
  if (views_.empty()) throw InternalError(fmt::format("check {} of lab {} has no view", check.name, c.lab.name));
}

CheckResult CheckRun::run() {
  // A hung program costs one timeout per grade: a check whose program already timed out, or
  // one past the submission's budget, is `timeout` without rendering anything.
  const std::string hang_key = c_.run.hang_key(submission_job(views_[0]));
  if (c_.run.budget_exhausted()) return not_rendered(c_.run.budget_message(c_.lab.lang));
  if (auto it = c_.run.hung.find(hang_key); it != c_.run.hung.end())
    return not_rendered(
        tr(c_.lab.lang, Msg::not_rendered_hung, it->second));
  if (std::string why = calls_a_hung_file(); !why.empty()) return not_rendered(why);
  if (untouched_template()) return not_attempted();
  if (auto cached = cached_result()) return *cached;
  // The reference renders run on the reference worker in a second thread while the submission
  // renders here: two processes on two cores. A compile error is the same on every view, so
  // the submission stops at the first one; a timeout would repeat on every view, so it stops there too.
  const std::size_t n = views_.size();
  std::atomic<std::size_t> views_needed{n};  // the reference stops at the submission's last
  std::vector<std::promise<RenderResult>> reference_promises(n);
  std::vector<std::shared_future<RenderResult>> reference_views;
  for (auto& p : reference_promises) reference_views.push_back(p.get_future().share());
  auto reference_future = std::async(std::launch::async, [&] {
    std::size_t i = 0;
    try {
      for (; i < n && i < views_needed; ++i)
        reference_promises[i].set_value(
            c_.reference.render(c_.reference.job(check_.program, check_.defines, views_[i], {}, res_)));
    } catch (...) {
      for (std::size_t k = i; k < n; ++k) reference_promises[k].set_exception(std::current_exception());
      throw;
    }
  });
  std::vector<RenderResult> submissions;
  submissions.reserve(n);  // judged in the background by reference: never moved
  // A view that rendered is judged (its metrics) in the background while the next one renders;
  // the verdicts are taken in view order below, so the first error is still the first view's.
  std::vector<ViewResult> judged(n);
  std::vector<std::future<void>> judging;
  struct WaitAll {  // the background tasks use this frame: it is left only once they are done
    std::vector<std::future<void>>& tasks;
    ~WaitAll() {
      for (auto& t : tasks)
        if (t.valid()) t.wait();
    }
  } wait_all{judging};
  std::string unrendered_reason;  // why the views after the submission's last were not rendered
  for (const ViewInstance& view : views_) {
    if (c_.run.budget_exhausted()) {
      unrendered_reason = c_.run.budget_message(c_.lab.lang);
      break;
    }
    RenderJob job = submission_job(view);
    submissions.push_back(cached_render(job));
    RenderOutcome o = submissions.back().outcome;
    if (o == RenderOutcome::ok) {
      const std::size_t vi = submissions.size() - 1;
      judging.push_back(run_in_background(
          [this, view = &views_[vi], ref = reference_views[vi], sub = &submissions[vi], out = &judged[vi]] {
            std::vector<Diagnostic> none;  // a render with an image has no diagnostics to keep
            *out = judge(*view, ref.get(), *sub, none);
          }));
    }
    if (o == RenderOutcome::compile_error || o == RenderOutcome::input_error) break;
    if (o == RenderOutcome::timeout) {
      const std::string where = fmt::format("check {}, view {}", check_.name, view.name);
      c_.run.hung.emplace(hang_key, where);
      // In an isolated check the one student file is the one that hangs.
      for (auto& [name, file] : job.exercise_files)
        if (!file.confidential && check_.exercise != "all")
          c_.run.hung_files.emplace(c_.run.file_key(file.path), where);
      unrendered_reason = tr(c_.lab.lang, Msg::not_rendered_view_timeout, view.name);
      c_.submission_worker.prestart();  // the killed worker's successor starts while the reference finishes
      break;
    }
  }
  views_needed = submissions.size();
  reference_future.get();

  CheckResult result = header();
  std::vector<Diagnostic> diagnostics;
  for (std::size_t vi = 0, next = 0; vi < submissions.size(); ++vi) {
    const RenderResult& sub = submissions[vi];
    ViewResult v;
    if (sub.outcome == RenderOutcome::ok) {
      judging[next++].get();  // rethrows what judging the view threw
      v = std::move(judged[vi]);
    } else {
      v = judge(views_[vi], reference_views[vi].get(), sub, diagnostics);
    }
    result.views.push_back(v);
    // A compile error is the same on every view: the views not rendered share its verdict.
    if (sub.outcome == RenderOutcome::compile_error || sub.outcome == RenderOutcome::input_error) {
      for (std::size_t i = result.views.size(); i < views_.size(); ++i)
        result.views.push_back(unrendered_view(views_[i].name, v.status, v.message));
      break;
    }
  }
  // Stopped at a timeout or at the budget.
  for (std::size_t i = result.views.size(); i < views_.size(); ++i)
    result.views.push_back(unrendered_view(views_[i].name, Status::timeout, unrendered_reason));
  for (const RenderResult& sub : submissions)
    if (sub.stats.contains("uniforms_read"))
      for (const auto& u : sub.stats["uniforms_read"])
        if (std::find(result.uniforms_read.begin(), result.uniforms_read.end(), u.get<std::string>()) ==
            result.uniforms_read.end())
          result.uniforms_read.push_back(u.get<std::string>());
  CheckVerdict verdict = summarize(check_, result.views, c_.lab.lang);
  result.status = verdict.status;
  result.points = verdict.points;
  result.message = verdict.message;
  result.diagnostics = check_diagnostics(diagnostics, c_.submission_root);
  // Every view rendered an image: only then is the submission an answer another answer can be
  // (an accepted variant) or a known mistake can explain.
  const bool all_rendered = submissions.size() == views_.size() &&
                            std::all_of(submissions.begin(), submissions.end(),
                                        [](const RenderResult& r) { return r.outcome == RenderOutcome::ok; });
  const bool stress = check_.compare == "stress";  // judged against double precision: no variant, no diagnosis
  if (stress && all_rendered && result.status == Status::fail) {
    result.message = stress_message(result);
    if (hint_level() == HintLevel::full && !check_.hint.empty()) result.message += tr(c_.lab.lang, Msg::hint, check_.hint);
  }
  if (!stress && all_rendered && result.status != Status::pass) accept_variant(result, submissions);
  if (!stress && all_rendered && result.status == Status::fail) {
    const HintLevel level = hint_level();
    if (level != HintLevel::none) result.diagnosis = diagnose_failure(result, submissions);
    result.message = failure_message(result.message, check_,
                                     {result.diagnosis && !result.diagnosis->mistake.empty()
                                          ? find_mistake(result.diagnosis->mistake)
                                          : nullptr,
                                      0, 0},
                                     level, c_.lab.lang);
  } else if (result.status == Status::fail && hint_level() == HintLevel::full && !check_.hint.empty()) {
    result.message += tr(c_.lab.lang, Msg::hint, check_.hint);  // a view without an image: the hint still helps
  }
  store_result(submissions, result);
  return result;
}

HintLevel CheckRun::hint_level() const {
  const std::string& text = c_.options.hints.empty() ? c_.lab.hints : c_.options.hints;
  return parse_hint_level(text).value_or(HintLevel::diagnosis);
}

const MistakeSpec* CheckRun::find_mistake(const std::string& name) const {
  for (const MistakeSpec& m : c_.lab.mistakes)
    if (m.name == name) return &m;
  return nullptr;
}

RenderJob CheckRun::submission_job(const ViewInstance& view) const {
  return make_render_job(c_.lab, c_.reference_dir, c_.submission_dir, check_.program, check_.defines, view,
                         check_.exercise, {}, res_);
}

CheckResult CheckRun::header() const {
  CheckResult r;
  r.name = check_.name;
  r.exercise = check_.exercise;
  r.max_points = check_.points;
  r.bonus = check_.bonus;
  return r;
}

// One view's verdict; the first failed render's diagnostics go to `diagnostics`.
ViewResult CheckRun::judge(const ViewInstance& view, const RenderResult& ref, const RenderResult& sub,
                 std::vector<Diagnostic>& diagnostics) {
  const Lab& lab = c_.lab;
  if (ref.outcome != RenderOutcome::ok)
    throw_reference_failure(ref, fmt::format("lab {} check {} view {}", lab.name, check_.name, view.name));
  // Such a view grades nothing: a template that draws nothing too would earn its points.
  if (check_.compare != "stress" && draws_nothing(ref.image, lab.clear_color))
    throw InputError(fmt::format("the reference draws nothing in view '{}' of check {} (every pixel is the "
                                 "clear colour): aim the view at the mesh, or drop it from the check",
                                 view.name, check_.name),
                     lab.toml_file, view.line);
  ViewResult v;
  v.name = view.name;
  if (sub.outcome != RenderOutcome::ok) {
    v.status = status_of(sub.outcome);
    v.message = printable(sub.message);
    // The worker answers an allocation that failed under its memory limit with what() of
    // std::bad_alloc: the student's shader ran out of memory, a crash like a killed worker.
    if (sub.outcome == RenderOutcome::internal_error && sub.message.find("bad_alloc") != std::string::npos) {
      v.status = Status::crash;
      v.message = tr(c_.lab.lang, Msg::out_of_memory, c_.options.worker_memory_mb);
    }
    if (diagnostics.empty()) diagnostics = sub.diagnostics;
    return v;
  }
  if (check_.compare == "stress") return judge_stress(view, ref, sub);
  const fs::path& image_dir = c_.options.image_dir;
  Image heat;
  auto t_metrics = Clock::now();
  Evaluation e = evaluate(check_, ref.image, sub.image, !image_dir.empty(), image_dir.empty() ? nullptr : &heat,
                          c_.lab.lang);
  RenderStats cost;
  cost.metrics_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_metrics).count();
  c_.stats.add(cost);
  v.status = e.status;
  v.message = e.reason;
  v.metrics = e.metrics;
  if (!image_dir.empty()) {
    fs::path dir = fs::path(file_slug(lab.name)) / file_slug(check_.name);
    std::string stem = file_slug(view.name);
    ViewImages images{(dir / (stem + "_submission.png")).string(), (dir / (stem + "_reference.png")).string(),
                      (dir / (stem + "_heatmap.png")).string()};
    save(images.submission, display(sub.image));
    save(images.reference, display(ref.image));
    save(images.heatmap, heat);
    v.images = images;
  }
  return v;
}

const StressSpec& CheckRun::stress_spec() const {
  for (const StressSpec& s : c_.lab.stresses)
    if (s.name == check_.stress) return s;
  throw InternalError(fmt::format("check {} names no [[stress]] of lab {}", check_.name, c_.lab.name));
}

// A stress view passes when the submission's float result holds at this input value: no NaN or
// Inf, |value| within finite_max, and within `bound` of the same formula in double (b, a). max_abs
// is its largest difference from the reference's float result, as for a values probe (so
// mutate can tell an equivalent mutant); NaN or Inf on one side only is an infinite difference.
ViewResult CheckRun::judge_stress(const ViewInstance& view, const RenderResult& ref, const RenderResult& sub) {
  const StressSpec& s = stress_spec();
  const StressPoint p = measure_stress(sub.image, s);
  double max_abs = 0;
  const auto& a = sub.image.pixels;
  const auto& b = ref.image.pixels;
  if (a.size() != b.size() || sub.image.channels != 4 || ref.image.channels != 4) {
    max_abs = std::numeric_limits<double>::infinity();
  } else {
    for (std::size_t i = 0; i + 3 < a.size(); i += 4)
      for (int ch = 0; ch < 2; ++ch) {
        const double x = a[i + ch], y = b[i + ch];
        if (std::isfinite(x) && std::isfinite(y)) max_abs = std::max(max_abs, std::abs(x - y));
        else if (!(std::isnan(x) && std::isnan(y)) && x != y) max_abs = std::numeric_limits<double>::infinity();
      }
  }
  ViewResult v;
  v.name = view.name;
  v.metrics = {{"nan", double(p.nan_count)},
               {"inf", double(p.inf_count)},
               {"stress_error", p.max_error},
               {"stress_value", p.max_abs},
               {"max_abs", max_abs}};
  v.status = p.breakdown.empty() ? Status::pass : Status::fail;
  const long results = long(sub.image.pixels.size() / 4) * 2;
  if (p.nan_count + p.inf_count > 0)
    v.message = tr(c_.lab.lang, Msg::stress_nonfinite, p.nan_count, p.inf_count, results);
  else if (s.finite_max && p.max_abs > *s.finite_max)
    v.message = tr(c_.lab.lang, Msg::stress_unbounded, p.max_abs, *s.finite_max);
  else if (p.max_error > s.bound)
    v.message = tr(c_.lab.lang, Msg::stress_error, p.max_error, s.bound);
  return v;
}

// "breaks down at view angle (deg) = 88: the result reaches |1.07|, over the bound 1 (3/10 input values)".
std::string CheckRun::stress_message(const CheckResult& result) const {
  std::size_t failed = 0;
  const ViewResult* first = nullptr;
  for (const ViewResult& v : result.views)
    if (v.status == Status::fail) {
      ++failed;
      if (!first) first = &v;
    }
  if (!first) return result.message;
  return tr(c_.lab.lang, Msg::stress_breaks_down, first->name, first->message, failed, result.views.size());
}

void CheckRun::save(const fs::path& rel, const Image& img) {
  if (!img.empty()) write_image(c_.options.image_dir / rel, img);
}

Image CheckRun::display(const Image& img) const {
  return check_.compare == "values" ? take_channels(img, 3) : display_srgb8(img);
}

// A student file that hung in its own (isolated) check hangs wherever it is called: a later
// check of that exercise, or one whose program calls it (asked of the worker without drawing),
// is not run again. A whole-program check that does not call it is graded as usual.
std::string CheckRun::calls_a_hung_file() {
  if (c_.run.hung_files.empty()) return {};
  RenderJob job = submission_job(views_[0]);
  for (auto& [name, file] : job.exercise_files) {
    if (file.confidential) continue;
    const auto hung = c_.run.hung_files.find(c_.run.file_key(file.path));
    if (hung == c_.run.hung_files.end()) continue;
    bool called = check_.exercise != "all";
    if (!called) {
      job.calls_only = true;
      const RenderResult r = c_.submission_worker.render(job);
      if (r.outcome == RenderOutcome::ok && r.stats.contains("exercises_called"))
        for (const auto& f : r.stats["exercises_called"]) called = called || f.get<std::string>() == name;
    }
    if (called)
      return tr(c_.lab.lang, Msg::not_rendered_calls_hung, name, hung->second);
  }
  return {};
}

CheckResult CheckRun::not_attempted() const {
  CheckResult r = header();
  r.status = Status::skip;
  const std::string why =
      tr(c_.lab.lang, check_.exercise == "all" ? Msg::not_attempted_all : Msg::not_attempted_file);
  for (auto& v : views_) r.views.push_back(unrendered_view(v.name, Status::skip, why));
  r.message = why;
  RenderStats skipped;
  skipped.not_attempted = 1;
  c_.stats.add(skipped);
  return r;
}

// A check none of whose views is rendered (its program hung before, the budget is spent).
CheckResult CheckRun::not_rendered(const std::string& why) const {
  CheckResult r = header();
  r.status = Status::timeout;
  for (auto& v : views_) r.views.push_back(unrendered_view(v.name, Status::timeout, why));
  r.message = tr(c_.lab.lang, Msg::views_fail, views_.size(), views_.size(), why);
  return r;
}


CheckResult grade_check(LabContext& c, const CheckSpec& check) {
  const RenderStats before = c.stats.snapshot();
  auto t_check = Clock::now();
  CheckResult result = CheckRun(c, check).run();
  // What this check cost: textures are generated once per worker, by the first check that samples them.
  result.stats = c.stats.snapshot() - before;
  result.stats.wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_check).count();
  return result;
}

std::vector<RenderJob> renders_needed(LabContext& c, const CheckSpec& check) {
  return CheckRun(c, check).renders_needed();
}

CheckResult refused_check(const CheckSpec& check, const std::string& message) {
  CheckResult r;
  r.name = check.name;
  r.exercise = check.exercise;
  r.status = Status::fail;
  r.max_points = check.points;
  r.bonus = check.bonus;
  r.message = message;
  return r;
}

std::vector<CheckDiagnostic> check_diagnostics(const std::vector<Diagnostic>& ds, const fs::path& submission_root) {
  std::vector<CheckDiagnostic> out;
  // A student's bytes (ESC, form feed, invalid UTF-8) are made printable here, at the source, so
  // the JSON and everything derived from it (table, exports, report) carry no raw control bytes.
  for (Diagnostic d : ds) {
    CheckDiagnostic cd;
    if (!d.file.empty() && !d.instructor_code) {
      // Display paths start at the grader's working folder (the workers' display_base).
      fs::path file = fs::absolute(fs::path(d.file)).lexically_normal();
      fs::path rel = file.lexically_relative(submission_root);
      if (!rel.empty() && *rel.begin() != "..") cd.submission_path = printable(rel.string());
    }
    for (std::string* text : {&d.file, &d.severity, &d.message, &d.source_line}) *text = printable(*text);
    for (std::string& line : d.excerpt) line = printable(line);
    cd.diagnostic = d;
    out.push_back(std::move(cd));
  }
  return out;
}

}  // namespace shadelab::grading
