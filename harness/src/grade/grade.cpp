// Grading a submission: the options checked, the labs loaded and the checks selected before
// any render, two render workers (reference and submission), one lab after the other, and how
// the result was made.
#include "shadelab/grade.hpp"

#include <fmt/format.h>
#include <fnmatch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "grade/lab_grader.hpp"
#include "grade/submission_run.hpp"
#include "shadelab/diagnose.hpp"
#include "shadelab/error.hpp"
#include "shadelab/text.hpp"
#include "shadelab/util.hpp"

namespace shadelab {
namespace fs = std::filesystem;
using grading::Clock;

std::size_t worker_memory_floor_mb() {
  // llvmpipe starts one rasteriser thread per core (LP_NUM_THREADS overrides, Mesa caps it),
  // and each costs address space. Measured with the reference submission on the bundled labs
  // (RLIMIT_AS, cold caches, 2 cores): 928 MB fails (bad_alloc generating caillou's caustics),
  // 1024 MB passes; LP_NUM_THREADS=16 adds ~70 MB a thread (the tiny lab needs ~1700 MB, the
  // bundled labs pass at 2048). The floor, 1024 + 80 per thread, keeps a margin over both.
  unsigned threads = std::thread::hardware_concurrency();
  if (const char* env = std::getenv("LP_NUM_THREADS")) threads = unsigned(std::max(0, std::atoi(env)));
  threads = std::min(threads, 32u);
  return kWorkerMemoryBaseMb + kWorkerMemoryPerThreadMb * threads;
}

// The GL backend, renderer and version as a worker reports them. When every render came from the
// caches no worker ran: the record of the last start of this backend on this host is used instead
// of starting one only to ask (RenderWorker::gl_info_for_keys).
static nlohmann::json gl_info_without_starting(RenderWorker& submission, RenderWorker& reference) {
  if (submission.starts() > 0) return submission.gl_info();
  if (reference.starts() > 0) return reference.gl_info();
  return submission.gl_info_for_keys();
}

int auto_submission_workers() {
  double load[1] = {0.0};
  const unsigned cores = std::thread::hardware_concurrency();
  if (cores < 2 || ::getloadavg(load, 1) != 1) return 1;
  return load[0] < double(cores) ? 2 : 1;
}

GradeResult grade_submission(const GradeOptions& options) {
  fs::path root = fs::absolute(options.root).lexically_normal();
  if (!fs::is_directory(root / "labs"))
    throw InputError("no labs/ folder here: run shadelab from the repository root or pass --root", root);
  if (!fs::is_directory(root / "reference")) throw InputError("no reference/ folder next to labs/", root);
  if (!fs::is_directory(options.submission))
    throw InputError(
        "the submission folder does not exist (pass --submission DIR, a folder holding one folder per lab)",
        options.submission);
  if (!std::isfinite(options.render_timeout_s) || options.render_timeout_s <= 0)
    throw InputError(
        fmt::format("the render time limit must be a finite number of seconds > 0, not {}", options.render_timeout_s));
  if (options.worker_memory_mb < worker_memory_floor_mb())
    throw InputError(
        fmt::format("a memory limit of {} MB is below {} MB, the least the render worker needs on "
                    "this machine; give at least {}",
                    options.worker_memory_mb, worker_memory_floor_mb(), worker_memory_floor_mb()));
  // A lab named twice is graded once (its points would count twice).
  std::vector<std::string> names;
  for (auto& n : options.labs.empty() ? list_labs(root / "labs") : options.labs)
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  for (auto& n : names) {
    if (n.empty() || n == "." || n == ".." || n.find('/') != std::string::npos)
      throw InputError(fmt::format("'{}' is not a lab name: name a folder of labs/ (known: {})", printable(n),
                                   fmt::join(list_labs(root / "labs"), ", ")),
                       root / "labs");
  }
  for (auto& n : names)
    if (!fs::exists(root / "labs" / n / "lab.toml"))
      throw InputError(
          fmt::format("no lab named '{}' (known: {})", n, fmt::format("{}", fmt::join(list_labs(root / "labs"), ", "))),
          root / "labs");
  if (!options.hints.empty() && !parse_hint_level(options.hints))
    throw InputError(fmt::format("'{}' is not a hint level: use none, diagnosis or full", printable(options.hints)));
  if (!std::isfinite(options.budget_s) || options.budget_s < 0)
    throw InputError(
        fmt::format("the time budget must be a finite number of seconds >= 0 (0 = none), not {}", options.budget_s));
  // The labs load first: the progress line needs the number of checks, and a --check or
  // --exercise glob that selects nothing is bad input before any render.
  std::vector<Lab> labs_to_grade;
  for (auto& n : names) labs_to_grade.push_back(load_lab(root / "labs" / n, options.lang));
  grading::SubmissionRun run;
  run.budget_s = options.budget_s;
  run.progress = options.progress;
  auto unmatched = [&](const std::vector<std::string>& globs, const char* flag, const char* what, auto name_of) {
    std::vector<std::string> known;
    for (auto& lab : labs_to_grade)
      for (auto& c : lab.checks)
        if (std::find(known.begin(), known.end(), name_of(c)) == known.end()) known.push_back(name_of(c));
    for (auto& g : globs) {
      bool any = false;
      for (auto& k : known) any = any || ::fnmatch(g.c_str(), k.c_str(), 0) == 0;
      if (!any)
        throw InputError(fmt::format("{} '{}' matches no {} of the labs graded (known: {})", flag, printable(g), what,
                                     fmt::join(known, ", ")));
    }
  };
  unmatched(options.check_globs, "--check", "check", [](const CheckSpec& c) { return c.name; });
  unmatched(options.exercise_globs, "--exercise", "check's exercise", [](const CheckSpec& c) { return c.exercise; });
  std::vector<bool> lab_selected;
  for (auto& lab : labs_to_grade) {
    std::size_t n =
        std::count_if(lab.checks.begin(), lab.checks.end(), [&](auto& c) { return grading::selected(options, c); });
    run.total += n;
    lab_selected.push_back(n > 0);  // a lab none of whose checks is selected is left out
  }
  if (run.total == 0)
    throw InputError("--check and --exercise together select no check (each matches some, but never the same one)");
  fs::path cache_dir = cache_folder(root, options.cache_dir);
  WorkerOptions wo;
  wo.root = root;
  wo.cache_dir = cache_dir;
  wo.display_base = fs::current_path();
  wo.timeout_s = options.render_timeout_s;
  wo.memory_mb = options.worker_memory_mb;
  wo.role = "submission";
  wo.backend = options.backend;
  // Two workers: the trusted reference and the submission, so a student's timeout never costs
  // the reference's compiled programs and textures.
  RenderWorker submission_worker(wo);
  RenderWorker second_submission_worker(wo);  // renders ahead on the second core (grade/prefetch.hpp)
  const int workers = options.submission_workers > 0 ? options.submission_workers : auto_submission_workers();
  wo.timeout_s = std::max(60.0, options.render_timeout_s);  // the reference is trusted: a slow machine is no verdict
  wo.memory_mb = std::max(WorkerOptions{}.memory_mb, options.worker_memory_mb);  // nor a student's memory limit
  wo.role = "reference";
  RenderWorker reference_worker(wo);
  // Neither is started here: a re-grade served from the render caches starts no worker at all.

  GradeResult result;
  result.submission = fs::absolute(options.submission).lexically_normal().string();
  result.seed = options.seed;
  auto t0 = Clock::now();
  run.start = t0;
  const std::string date = utc_now();
  RunInfo& info = result.run;
  for (std::size_t i = 0; i < labs_to_grade.size(); ++i) {
    if (!lab_selected[i]) continue;
    const Lab& lab = labs_to_grade[i];
    info.labs.push_back(lab.name);
    LabResult l = grading::grade_lab(options, lab, root, cache_dir, reference_worker, submission_worker, run,
                                     workers >= 2 ? &second_submission_worker : nullptr);
    result.score += l.score;
    result.max_score += l.max_score;
    result.labs.push_back(std::move(l));
  }
  result.stats = {std::chrono::duration<double, std::milli>(Clock::now() - t0).count(),
                  reference_worker.starts(),
                  submission_worker.starts(),
                  reference_worker.start_ms(),
                  submission_worker.start_ms(),
                  second_submission_worker.starts(),
                  second_submission_worker.start_ms()};
  nlohmann::json gl = gl_info_without_starting(submission_worker, reference_worker);
  info.shadelab_version = SHADELAB_VERSION;
  info.backend = gl.value("backend", options.backend);
  info.gl_renderer = gl.value("gl_renderer", "");
  info.gl_version = gl.value("gl_version", "");
  info.date = date;
  info.seed = options.seed;
  // What the result depends on, so a later `report --grade-json` can tell a stale one.
  info.root = fs::absolute(root).lexically_normal().string();
  info.inputs = content_fingerprint({options.submission, root / "labs", root / "reference"});
  info.timeout_s = options.render_timeout_s;
  info.memory_mb = options.worker_memory_mb;
  info.budget_s = options.budget_s;
  info.checks = options.check_globs;
  info.exercises = options.exercise_globs;
  info.showcases = options.showcases;
  info.sweeps = options.sweeps;
  return result;
}

}  // namespace shadelab
