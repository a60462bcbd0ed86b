// Check orchestration: one check of one submission rendered at every view (the reference in a
// second thread), each view judged, the check summed up; hangs and the budget cut it short.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "grade/submission_run.hpp"
#include "shadelab/grade.hpp"
#include "shadelab/study.hpp"
#include "shadelab/views.hpp"
#include "study/render_cache.hpp"

namespace shadelab::grading {

// Where one lab of one submission is graded from, and with what.
struct LabContext {
  const GradeOptions& options;
  const Lab& lab;
  std::filesystem::path reference_dir, submission_dir;
  std::filesystem::path submission_root;  // absolute: the folder holding one folder per lab
  ReferenceRenders& reference;
  RenderWorker& submission_worker;
  SubmissionRun& run;
  SharedRenderStats& stats;
  // Submission renders cached by content: null = none. The fingerprint is what every render of
  // this lab depends on besides its own files and job (lab, reference, textures, helpers, renderer).
  RenderCache* submission_cache = nullptr;
  std::string submission_fingerprint;
  // student/<lab>: a check whose every submission file equals its template here is `skip`
  // ("not attempted") without rendering. Empty: never (grading the templates themselves).
  std::filesystem::path template_dir;
  // The lab's submission renders made ahead by two workers (grade/prefetch.hpp); null = none.
  class SubmissionPrefetch* prefetch = nullptr;
};

// The check's verdict, with what it cost in `stats`.
CheckResult grade_check(LabContext& context, const CheckSpec& check);

// The submission renders grade_check would ask a worker for now (CheckRun::renders_needed).
std::vector<RenderJob> renders_needed(LabContext& context, const CheckSpec& check);

// A check refused before rendering (no lab folder, a link loop): fail, 0 points, `message`.
CheckResult refused_check(const CheckSpec& check, const std::string& message);

// The submission's diagnostics made printable, each with its path in the submission when it lies there.
std::vector<CheckDiagnostic> check_diagnostics(const std::vector<Diagnostic>& diagnostics,
                                               const std::filesystem::path& submission_root);

}  // namespace shadelab::grading
