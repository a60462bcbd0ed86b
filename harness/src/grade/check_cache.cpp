// A check's caches: the submission's renders keyed by their files' contents, the job and the
// renderer, and whole check results keyed by those renders, the check, the lab and the hints.
#include "grade/check_run.hpp"
#include "grade/prefetch.hpp"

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

// The key of the submission's render of `job`: its files' code (or, for a compile error, which
// quotes them, their exact contents), the job, the lab's fingerprint.
std::string CheckRun::submission_key(const RenderJob& job, bool exact) {
  std::string files = exact ? "exact\n" : "code\n";
  for (auto& [name, file] : job.exercise_files)
    if (!file.confidential) files += (exact ? c_.run.file_key(file.path) : c_.run.code_key(file.path)) + "\n";
  return c_.submission_cache->key(c_.submission_fingerprint + files, job.to_json().dump());
}

// A check's result depends only on the renders (both keyed by content), the check, the lab (its
// known mistakes and accepted variants are in the reference's fingerprint: the lab folder) and
// the hint level: an unchanged check is judged again without rendering or loading any image.
// Not when the grade writes images (they come from the renders).
std::string CheckRun::result_key() {
  if (!c_.submission_cache || !c_.options.image_dir.empty()) return {};
  RenderCache keyer{fs::path()};
  // The grader itself too: a rebuilt shadelab may judge (or word a verdict) differently.
  static const std::string grader = [] {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    auto size = fs::file_size(exe, ec);
    return fmt::format("{}:{}:{}", exe.string(), size, fs::last_write_time(exe, ec).time_since_epoch().count());
  }();
  nlohmann::json check = {{"grader", grader},
                          {"compare", check_.compare},
                          {"name", check_.name},
                          {"points", check_.points},
                          {"hints", int(hint_level())},
                          {"lang", lang_code(c_.lab.lang)},  // the message's language
                          {"require", thresholds_json(check_.require)},
                          {"expect", thresholds_json(check_.expect)}};
  std::string views;
  for (const ViewInstance& view : views_) {
    views += submission_key(submission_job(view)) + view.name + "\n";
    views += keyer.key(c_.reference.fingerprint(),
                       c_.reference.job(check_.program, check_.defines, view, {}, res_).to_json().dump()) + "\n";
  }
  return keyer.key(views, check.dump());
}

nlohmann::json CheckRun::thresholds_json(const Thresholds& t) {
  return {{"tolerance", t.tolerance}, {"nan_max", t.nan_max}, {"limits", t.limits}};
}

std::optional<CheckResult> CheckRun::cached_result() {
  const std::string key = result_key();
  if (key.empty()) return std::nullopt;
  nlohmann::json j;
  if (!c_.submission_cache->load_failure("check-" + key, j)) return std::nullopt;
  CheckResult result;
  try {
    result = j.get<CheckResult>();
  } catch (const std::exception&) {
    return std::nullopt;  // an unreadable entry: judge again
  }
  result.stats = {};
  RenderStats hits;
  hits.submission_cache_hits = int(views_.size());
  c_.stats.add(hits);
  return result;
}

// Stores the final result (verdicts, accepted variant, diagnosis) when every view rendered (a
// compile error, a timeout or the budget keep their own paths: a timeout may not repeat).
void CheckRun::store_result(const std::vector<RenderResult>& submissions, const CheckResult& result) {
  if (submissions.size() != views_.size() || result.views.size() != views_.size()) return;
  for (const RenderResult& r : submissions)
    if (r.outcome != RenderOutcome::ok) return;
  if (const std::string key = result_key(); !key.empty())
    c_.submission_cache->store_failure("check-" + key, nlohmann::json(result));
}

// The submission's render of `job`, from the cache when the same files, job and renderer made
// it before; an image or a compile error is stored (a timeout or a crash may not repeat).
RenderResult CheckRun::cached_render(const RenderJob& job) {
  // Made ahead by the prefetch (which was given only what the render cache did not hold), or here.
  auto render = [&] {
    if (c_.prefetch)
      if (std::optional<SubmissionPrefetch::Render> made = c_.prefetch->take(job)) {
        c_.stats.add(made->stats);
        return std::move(made->result);
      }
    return timed_render(c_.submission_worker, job, c_.stats);
  };
  if (!c_.submission_cache) return render();
  const std::string key = submission_key(job), exact_key = submission_key(job, true);
  RenderResult r;
  nlohmann::json failure;
  if (c_.submission_cache->load(key, r.image)) {
    r.outcome = RenderOutcome::ok;
  } else if (c_.submission_cache->load_failure(exact_key, failure)) {
    r.outcome = RenderOutcome::compile_error;
    r.message = failure.value("message", "");
    for (const auto& d : failure.value("diagnostics", nlohmann::json::array()))
      r.diagnostics.push_back(diagnostic_from_json(d));
  } else {
    r = render();
    if (r.outcome == RenderOutcome::ok) {
      c_.submission_cache->store(key, r.image);
    } else if (r.outcome == RenderOutcome::compile_error) {
      nlohmann::json diagnostics = nlohmann::json::array();
      for (const auto& d : r.diagnostics) diagnostics.push_back(diagnostic_to_json(d));
      c_.submission_cache->store_failure(exact_key, {{"message", r.message}, {"diagnostics", diagnostics}});
    }
    return r;
  }
  RenderStats hit;
  hit.submission_cache_hits = 1;
  c_.stats.add(hit);
  return r;
}

std::vector<RenderJob> CheckRun::renders_needed() {
  // What run() looks at before it renders, in the same order (calls_a_hung_file asks a worker:
  // after any hang the prefetch is left out).
  if (c_.run.budget_exhausted() || !c_.run.hung.empty() || !c_.run.hung_files.empty()) return {};
  if (untouched_template()) return {};
  if (const std::string key = result_key(); !key.empty() && c_.submission_cache->has_failure("check-" + key))
    return {};  // not parsed here: run() reads it (an unreadable entry only costs the prefetch)
  std::vector<RenderJob> jobs;
  for (const ViewInstance& view : views_) {
    RenderJob job = submission_job(view);
    if (c_.submission_cache &&
        (c_.submission_cache->has(submission_key(job)) || c_.submission_cache->has_failure(submission_key(job, true))))
      continue;
    jobs.push_back(std::move(job));
  }
  return jobs;
}

// True when every file this check takes from the submission is byte for byte its template.
bool CheckRun::untouched_template() {
  if (c_.template_dir.empty()) return false;
  RenderJob job = submission_job(views_[0]);
  int files = 0;
  for (auto& [name, file] : job.exercise_files) {
    if (file.confidential) continue;
    ++files;
    if (!same_content(file.path, c_.template_dir / name)) return false;
  }
  return files > 0;
}

bool CheckRun::same_content(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (!fs::is_regular_file(a, ec) || !fs::is_regular_file(b, ec) || fs::file_size(a, ec) != fs::file_size(b, ec))
    return false;
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  return std::equal(std::istreambuf_iterator<char>(fa), {}, std::istreambuf_iterator<char>(fb));
}

}  // namespace shadelab::grading
