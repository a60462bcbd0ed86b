// One lab of one submission.
#include "grade/lab_grader.hpp"

#include <fmt/format.h>
#include <fnmatch.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>

#include "shadelab/util.hpp"

#include "grade/check_grader.hpp"
#include "grade/prefetch.hpp"

namespace shadelab::grading {
namespace fs = std::filesystem;

namespace {

// A submission's exercise file that is a symbolic link loop cannot be read: a verdict on that
// file, said plainly (the include resolver would only find "no such file").
std::string link_loop(const Lab& lab, const fs::path& submission_dir, const CheckSpec& check) {
  for (auto& e : lab.exercises) {
    if (check.exercise != "all" && check.exercise != e.name) continue;
    std::error_code ec;
    (void)fs::status(submission_dir / e.file, ec);
    if (ec == std::errc::too_many_symbolic_link_levels)
      return fmt::format("{} is a link loop (a symbolic link that leads back to itself): replace it with the file",
                         (submission_dir / e.file).string());
  }
  return {};
}

}  // namespace

bool selected(const GradeOptions& o, const CheckSpec& check) {
  auto any = [](const std::vector<std::string>& globs, const std::string& name) {
    if (globs.empty()) return true;
    for (auto& g : globs)
      if (::fnmatch(g.c_str(), name.c_str(), 0) == 0) return true;
    return false;
  };
  return any(o.check_globs, check.name) && any(o.exercise_globs, check.exercise);
}

LabResult grade_lab(const GradeOptions& options, const Lab& lab, const fs::path& root, const fs::path& cache_dir,
                    RenderWorker& reference_worker, RenderWorker& submission_worker, SubmissionRun& run,
                    RenderWorker* second_submission_worker) {
  const auto t_lab = Clock::now();
  const fs::path reference_dir = fs::weakly_canonical(root / "reference" / lab.name);
  // Not canonical: a lab folder that is a symlink (to reference/, say) must stay what it
  // claims to be, so that the include resolver's canonical checks see where it really points.
  const fs::path submission_dir = fs::absolute(options.submission / lab.name).lexically_normal();
  SharedRenderStats stats;
  ReferenceRenders reference(lab, reference_dir, cache_dir, reference_worker, stats);
  LabContext context{options,
                     lab,
                     reference_dir,
                     submission_dir,
                     fs::absolute(options.submission).lexically_normal(),
                     reference,
                     submission_worker,
                     run,
                     stats,
                     nullptr,
                     {},
                     {}};
  // Submission renders are cached by content. Besides the job and the files it compiles, a
  // render depends on the lab, the reference, the textures (the reference's fingerprint), any
  // helper file of the submission an exercise may include, and where messages are located.
  RenderCache submission_cache(cache_dir / "submission-renders");
  if (options.render_cache) {
    context.submission_cache = &submission_cache;
    std::vector<fs::path> helpers;
    std::error_code ec;
    for (auto it = fs::directory_iterator(submission_dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
      std::string name = it->path().filename().string();
      if (std::none_of(lab.exercises.begin(), lab.exercises.end(), [&](auto& e) { return e.file == name; }))
        helpers.push_back(it->path());
    }
    std::sort(helpers.begin(), helpers.end());
    std::string helper_hashes;
    for (auto& h : helpers) {
      std::ifstream in(h, std::ios::binary);
      std::ostringstream text;
      if (in) text << in.rdbuf();
      helper_hashes += fmt::format("{}:{}:{:016x};", h.filename().string(),
                                   fs::is_directory(h, ec) ? submission_cache.fingerprint({h}) : "", fnv1a(text.str()));
    }
    context.submission_fingerprint =
        reference.fingerprint() + "\n" + helper_hashes + "\n" + fs::current_path().string() + "\n";
  }
  // A template left as it is was not attempted; grading the templates themselves shows their verdicts.
  const fs::path template_dir = root / "student" / lab.name;
  std::error_code same_error;
  if (fs::is_directory(template_dir) && !fs::equivalent(template_dir, submission_dir, same_error))
    context.template_dir = template_dir;

  LabResult out;
  out.lab = lab.name;
  out.title = lab.title;
  out.lang = lab.lang;
  bool have_folder = fs::is_directory(submission_dir);
  std::string refusal = have_folder
                            ? ""
                            : fmt::format("no folder '{}': copy student/{} from the course files and fill it in",
                                          submission_dir.string(), lab.name);
  // The lab folder must really sit in the submission: a link to reference/ (or elsewhere) is refused.
  std::error_code ec;
  fs::path real_lab = fs::weakly_canonical(submission_dir, ec), real_sub = fs::weakly_canonical(options.submission, ec);
  auto [sub_end, lab_pos] = std::mismatch(real_sub.begin(), real_sub.end(), real_lab.begin(), real_lab.end());
  if (have_folder && sub_end != real_sub.end())
    refusal =
        fmt::format("'{}' is a link to {}: submit the files themselves", submission_dir.string(), real_lab.string());
  // Both cores: what the checks will render, made ahead by two workers (grade/prefetch.hpp), when
  // it spans two checks at least (one check's views share one program: a second worker would
  // compile it again).
  std::unique_ptr<SubmissionPrefetch> prefetch;
  if (second_submission_worker && refusal.empty()) {
    std::vector<std::vector<RenderJob>> planned;
    for (const CheckSpec& check : lab.checks)
      if (selected(options, check) && link_loop(lab, submission_dir, check).empty())
        planned.push_back(renders_needed(context, check));
    if (std::count_if(planned.begin(), planned.end(), [](auto& jobs) { return !jobs.empty(); }) >= 2) {
      prefetch = std::make_unique<SubmissionPrefetch>(std::move(planned), submission_worker, *second_submission_worker,
                                                      [&run] { return run.budget_exhausted(); });
      context.prefetch = prefetch.get();
    }
  }
  for (const CheckSpec& check : lab.checks) {
    if (!selected(options, check)) continue;
    run.report(lab.name, check.name, false);
    std::string why = refusal.empty() ? link_loop(lab, submission_dir, check) : refusal;
    CheckResult c = why.empty() ? grade_check(context, check) : refused_check(check, why);
    run.report(lab.name, check.name, true, c.status);
    out.score += c.points;
    if (!check.bonus) out.max_score += check.points;
    out.checks.push_back(std::move(c));
  }
  if (options.showcases)
    for (auto& s : lab.showcases) out.showcases.push_back(run_showcase(reference, s, options.image_dir));
  if (options.sweeps)
    for (auto& s : lab.sweeps) out.sweeps.push_back(run_sweep(reference, s));
  prefetch.reset();  // its workers idle before the lab's totals are taken
  context.prefetch = nullptr;
  out.stats = stats.snapshot();
  out.stats.wall_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_lab).count();
  return out;
}

}  // namespace shadelab::grading
