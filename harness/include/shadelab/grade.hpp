// Grading: checks × views × parameter sets → verdicts, points, scores; showcases and sweeps for
// the report. The pieces: views.hpp (what is rendered), verdict.hpp (how a view and a check are
// judged), study.hpp (reference renders, showcases, sweeps), results.hpp (the typed result).
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "shadelab/exports.hpp"
#include "shadelab/lab.hpp"
#include "shadelab/render.hpp"
#include "shadelab/results.hpp"
#include "shadelab/study.hpp"
#include "shadelab/util.hpp"
#include "shadelab/views.hpp"

namespace shadelab {

// Where a grade stands, for a progress line: sent as each check starts and as it ends.
struct GradeProgress {
  std::size_t done = 0, total = 0;  // checks finished so far / checks this grade runs
  std::string lab, check;           // the check starting or just finished
  bool finished = false;            // false: `check` starts now; true: it has its verdict
  Status status = Status::pass;     // the verdict when finished
  double elapsed_s = 0;             // since grading began
};

// Options shared by grade, render, report.
struct GradeOptions {
  std::filesystem::path root = ".";           // holds labs/ and reference/
  std::filesystem::path submission = "student";
  std::vector<std::string> labs;              // empty = every lab under root/labs
  std::uint64_t seed = 1;                     // random views
  std::filesystem::path image_dir;            // where to write per-view PNGs; empty = none
  std::filesystem::path cache_dir;            // reference images, textures; empty = root/.shadelab-cache
  double render_timeout_s = 10.0;             // wall-clock limit per render in the worker
  std::size_t worker_memory_mb = 4096;        // address-space limit of the worker process
  std::string backend = "osmesa";             // the workers' GL platform: "osmesa" or "egl" (--backend)
  bool showcases = false;                     // also render the lab's [[showcase]] progressions
  bool sweeps = false;                        // also run the lab's [[sweeps]]
  double budget_s = 0;                        // wall-clock budget of the whole submission; 0 = none
  bool render_cache = true;                   // reuse submission renders made from the same content
  int submission_workers = 0;                 // --workers: 2 = a second worker renders ahead, 1 = one, 0 = auto
  std::vector<std::string> check_globs;       // fnmatch globs on check names (any matches); empty = all
  std::vector<std::string> exercise_globs;
  std::optional<Lang> lang;                   // student-facing text (--lang); unset = each lab's [lab] lang
  std::string hints;                          // none | diagnosis | full; "" = each lab's [lab] hints    // fnmatch globs on checks' exercises ("all" included); empty = all
  std::function<void(const GradeProgress&)> progress;  // called as each check starts and ends; may be empty
};

// The least --memory-mb at which the render worker starts and renders the bundled labs' reference
// on this machine (it grows with llvmpipe's thread count): kWorkerMemoryBaseMb + per thread.
inline constexpr std::size_t kWorkerMemoryBaseMb = 1024, kWorkerMemoryPerThreadMb = 80;
std::size_t worker_memory_floor_mb();

// The submission workers a grade with `submission_workers` = 0 (auto) uses: 2 while the 1-minute
// load average is under the core count, else 1: on a busy machine the second worker only adds its
// start-up. Measured on 2 cores, a one-exercise re-grade, medians of 7: at load 1.6-1.9, 1.22 s
// with one worker and 0.98 s with two; at load 2.3-2.5, 1.09-1.29 s with one and 1.40-1.50 s with two.
int auto_submission_workers();

// Runs every check of the selected labs; never throws for a student's mistake (those are
// verdicts); throws InputError for bad input (lab.toml, paths) and InternalError for harness bugs.
// Image paths in the result are relative to options.image_dir.
GradeResult grade_submission(const GradeOptions& options);

}  // namespace shadelab
