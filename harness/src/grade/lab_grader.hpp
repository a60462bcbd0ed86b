// One lab of one submission: its checks in order (refused when the lab folder is missing or is
// a link), then its showcases and sweeps when asked.
#pragma once
#include <filesystem>

#include "grade/submission_run.hpp"
#include "shadelab/grade.hpp"

namespace shadelab::grading {

// True when `check` is among those --check/--exercise select (every check when both are empty).
bool selected(const GradeOptions& options, const CheckSpec& check);

LabResult grade_lab(const GradeOptions& options, const Lab& lab, const std::filesystem::path& root,
                    const std::filesystem::path& cache_dir, RenderWorker& reference_worker,
                    RenderWorker& submission_worker, SubmissionRun& run,
                    RenderWorker* second_submission_worker = nullptr);

}  // namespace shadelab::grading
