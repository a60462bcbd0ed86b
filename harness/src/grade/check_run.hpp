// One check's run (internal to the grade module): CheckRun renders every view of the submission
// and the reference, judges each view and sums the check up. check_grader.cpp has the run itself
// (views, verdicts, hung programs, the budget); check_alternatives.cpp the comparisons with other
// renders (the known mistakes a failing check looks like, accepted variants); check_cache.cpp the
// submission render and check result caches.
#pragma once
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "grade/check_grader.hpp"
#include "shadelab/diagnose.hpp"
#include "shadelab/lab.hpp"
#include "shadelab/render.hpp"
#include "shadelab/results.hpp"
#include "shadelab/views.hpp"

namespace shadelab::grading {

// A view whose render did not happen (timeout, budget, not attempted).
ViewResult unrendered_view(const std::string& name, Status status, const std::string& message);

class CheckRun {
public:
  CheckRun(LabContext& c, const CheckSpec& check);
  CheckResult run();
  // The submission renders run() would ask a worker for as things stand, in view order: none when
  // it would render nothing (a hang or the budget so far, an untouched template, a cached result),
  // and none of the views the render cache holds.
  std::vector<RenderJob> renders_needed();

private:
  HintLevel hint_level() const;
  const MistakeSpec* find_mistake(const std::string& name) const;

  // How close the submission's image is to `other` (a mistake's or a variant's render): nullopt
  // when it breaks the check's `require` thresholds, else the worst-view closeness (SSIM, or minus
  // the max |error| for probes). Non-finite values where both have one count as equal: a mistake
  // that divides by zero matches a submission that does the same.
  std::optional<double> closeness(const Image& other, const Image& submission) const;

  // The known mistake of the lab this failing submission looks like. Its renders are the
  // reference's with the mistake's file for its exercise, cached like the reference's.
  CheckDiagnosis diagnose_failure(const CheckResult& result, const std::vector<RenderResult>& submissions);

  // A check that does not pass against the reference but passes every view against one of its
  // accepted variants (as correct, written another way: the lab text's triplanar planes) passes.
  void accept_variant(CheckResult& result, const std::vector<RenderResult>& submissions);
  RenderJob submission_job(const ViewInstance& view) const;
  CheckResult header() const;

  // One view's verdict; the first failed render's diagnostics go to `diagnostics`.
  ViewResult judge(const ViewInstance& view, const RenderResult& ref, const RenderResult& sub,
                   std::vector<Diagnostic>& diagnostics);
  // compare = "stress": the check's [[stress]], a view's verdict, the failing check's message.
  const StressSpec& stress_spec() const;
  ViewResult judge_stress(const ViewInstance& view, const RenderResult& ref, const RenderResult& sub);
  std::string stress_message(const CheckResult& result) const;
  void save(const std::filesystem::path& rel, const Image& img);
  Image display(const Image& img) const;

  // A student file that hung in its own (isolated) check hangs wherever it is called: a later
  // check of that exercise, or one whose program calls it (asked of the worker without drawing),
  // is not run again. A whole-program check that does not call it is graded as usual.
  std::string calls_a_hung_file();

  // The key of the submission's render of `job`: its files' code (comments left out) or, with
  // `exact`, their contents (a compile error quotes them), the job, the lab's fingerprint.
  std::string submission_key(const RenderJob& job, bool exact = false);

  // A check's result depends only on the renders (both keyed by content), the check, the lab (its
  // known mistakes and accepted variants are in the reference's fingerprint: the lab folder) and
  // the hint level: an unchanged check is judged again without rendering or loading any image.
  // Not when the grade writes images (they come from the renders).
  std::string result_key();
  static nlohmann::json thresholds_json(const Thresholds& t);
  std::optional<CheckResult> cached_result();

  // Stores the final result (verdicts, accepted variant, diagnosis) when every view rendered (a
  // compile error, a timeout or the budget keep their own paths: a timeout may not repeat).
  void store_result(const std::vector<RenderResult>& submissions, const CheckResult& result);

  // The submission's render of `job`, from the cache when the same files, job and renderer made
  // it before; an image or a compile error is stored (a timeout or a crash may not repeat).
  RenderResult cached_render(const RenderJob& job);

  // True when every file this check takes from the submission is byte for byte its template.
  bool untouched_template();
  static bool same_content(const std::filesystem::path& a, const std::filesystem::path& b);
  CheckResult not_attempted() const;

  // A check none of whose views is rendered (its program hung before, the budget is spent).
  CheckResult not_rendered(const std::string& why) const;
  LabContext& c_;
  const CheckSpec& check_;
  std::array<int, 2> res_;
  std::vector<ViewInstance> views_;
};


}  // namespace shadelab::grading
