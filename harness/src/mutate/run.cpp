// Mutation testing of a lab's checks: every mutant of a reference exercise file is graded as a
// submission (that file mutated, the others the reference's) on the checks that can see it,
// through the grader's own check orchestration and one pair of render workers for the whole run.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <sstream>

#include "grade/check_grader.hpp"
#include "mutate/run_plan.hpp"
#include "grade/submission_run.hpp"
#include "shadelab/error.hpp"
#include "shadelab/grade.hpp"
#include "shadelab/lab.hpp"
#include "shadelab/lifecycle.hpp"
#include "shadelab/mutate.hpp"
#include "shadelab/render.hpp"
#include "shadelab/study.hpp"
#include "shadelab/text.hpp"
#include "shadelab/util.hpp"
#include "shadelab/views.hpp"

namespace shadelab {
namespace fs = std::filesystem;

namespace {

using namespace mutate_detail;
using Clock = std::chrono::steady_clock;

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw InternalError(fmt::format("cannot write the mutant file {}", path.string()));
}

// The run's folder of mutant submissions under the cache: removed when the run ends; one left
// by a killed run (its pid is dead) is removed by the next.
struct WorkFolder {
  fs::path path;
  explicit WorkFolder(const fs::path& cache_dir) {
    const fs::path parent = cache_dir / "mutants";
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) throw InputError(fmt::format("cannot create the folder for mutants: {}", ec.message()), parent);
    remove_stale_leftovers(parent, ".tmp");
    path = parent / fmt::format("run.tmp{}", ::getpid());
    fs::remove_all(path, ec);
    fs::create_directories(path, ec);
    if (ec) throw InputError(fmt::format("cannot create the folder for mutants: {}", ec.message()), path);
  }
  ~WorkFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// A compile or link error: the check rendered nothing (no view has metrics) and failed.
bool stillborn(const CheckResult& r) {
  if (r.status != Status::fail || r.views.empty()) return false;
  for (const ViewResult& v : r.views)
    if (!v.metrics.empty()) return false;
  return true;
}

// Every view passed with no difference at all from the reference at the precision the check
// compares (8-bit sRGB images, raw floats for values probes).
bool identical(const CheckResult& r) {
  if (r.views.empty()) return false;
  for (const ViewResult& v : r.views) {
    if (v.status != Status::pass) return false;
    auto max_abs = v.metrics.find("max_abs");
    if (max_abs == v.metrics.end() || max_abs->second != 0.0) return false;
    for (const char* k : {"nan", "inf"})
      if (auto it = v.metrics.find(k); it != v.metrics.end() && it->second != 0.0) return false;
  }
  return true;
}

bool kills(Status s) { return s == Status::fail || s == Status::timeout || s == Status::crash; }

// The first error of a stillborn mutant, on one line ("tiny/colour.glsl:9: error: no matching ...").
std::string first_error(const CheckResult& r) {
  std::string text = r.message;
  for (const ViewResult& v : r.views)
    if (!v.message.empty()) {
      text = v.message;
      break;
    }
  for (const CheckDiagnostic& d : r.diagnostics)
    if (d.diagnostic.severity != "warning") {
      text = d.display_text();
      break;
    }
  return printable(text.substr(0, text.find('\n')), false);
}

nlohmann::json score_json(std::size_t killed, std::size_t real) {
  return real == 0 ? nlohmann::json() : nlohmann::json(double(killed) / double(real));
}

struct Counts {
  std::size_t killed = 0, survived = 0, equivalent = 0, stillborn = 0;
  void add(const std::string& status) {
    if (status == "killed") ++killed;
    else if (status == "survived") ++survived;
    else if (status == "equivalent") ++equivalent;
    else ++stillborn;
  }
  Counts& operator+=(const Counts& o) {
    killed += o.killed, survived += o.survived, equivalent += o.equivalent, stillborn += o.stillborn;
    return *this;
  }
  nlohmann::json json() const {
    return {{"killed", killed}, {"survived", survived}, {"equivalent", equivalent}, {"stillborn", stillborn},
            {"mutants", killed + survived + equivalent + stillborn}};
  }
};

// What grading one mutant needs: the lab's grading context but for the run of the moment.
struct MutantGrader {
  const GradeOptions& options;
  const RunInput& in;
  fs::path submission_dir, submission_root;
  ReferenceRenders& reference;
  RenderWorker& submission_worker;
  SharedRenderStats& stats;
  int crash_retries = 0;

  CheckResult grade(const CheckSpec& check, grading::SubmissionRun& run) {
    grading::LabContext context{options,   in.lab,            in.reference_dir, submission_dir, submission_root,
                                reference, submission_worker, run,              stats};
    return grading::grade_check(context, check);
  }

  // The mutant's verdict on every check of `w` (the file already holds the mutant).
  nlohmann::json mutant(const Work& w, std::size_t i, Counts& counts, std::map<std::string, std::size_t>& killed_by,
                        std::map<std::string, std::size_t>& identical_on) {
    const Mutant& m = w.mutants[i];
    nlohmann::json jchecks = nlohmann::json::object();
    std::vector<std::string> killers;
    std::string status, message;
    bool all_identical = true;
    grading::SubmissionRun run;  // per mutant: a hang of one mutant says nothing of the next
    for (const CheckSpec* check : w.checks) {
      CheckResult r = grade(*check, run);
      // A crash may be the worker's (memory grown over hundreds of programs), not the mutant's:
      // the mutant gets a fresh worker once, and only a second crash kills it.
      if (r.status == Status::crash) {
        ++crash_retries;
        grading::SubmissionRun again;
        r = grade(*check, again);
      }
      if (stillborn(r)) {
        status = "stillborn";
        message = first_error(r);
        break;
      }
      const bool same = identical(r);
      all_identical = all_identical && same;
      jchecks[check->name] = same ? "identical" : to_string(r.status);
      if (kills(r.status)) killers.push_back(check->name);
      if (same) ++identical_on[check->name];
    }
    if (status.empty()) status = !killers.empty() ? "killed" : all_identical && !w.checks.empty() ? "equivalent" : "survived";
    if (status == "killed")
      for (auto& k : killers) ++killed_by[k];
    counts.add(status);
    nlohmann::json jm = {{"index", w.indices[i]}, {"op", m.op},         {"line", m.line},
                         {"before", m.before},    {"after", m.after},   {"status", status},
                         {"killed_by", killers},  {"checks", status == "stillborn" ? nlohmann::json::object() : jchecks}};
    if (!message.empty()) jm["message"] = message;
    return jm;
  }
};

// One exercise's section of the result: its mutants, and per check, of the real mutants
// (neither equivalent nor stillborn), how many it kills.
nlohmann::json exercise_json(const Work& w, const Counts& counts, nlohmann::json mutants,
                             std::map<std::string, std::size_t>& killed_by,
                             std::map<std::string, std::size_t>& identical_on) {
  const std::size_t real = counts.killed + counts.survived;
  nlohmann::json check_scores = nlohmann::json::array();
  for (const CheckSpec* check : w.checks) {
    const std::size_t k = killed_by[check->name];
    check_scores.push_back({{"name", check->name},
                            {"exercise", check->exercise},
                            {"killed", k},
                            {"missed", real - k},
                            {"identical", identical_on[check->name]},
                            {"score", score_json(k, real)}});
  }
  return {{"exercise", w.exercise->name},
          {"file", w.exercise->file},
          {"generated", w.generated},
          {"graded", w.mutants.size()},
          {"score", score_json(counts.killed, real)},
          {"counts", counts.json()},
          {"checks", check_scores},
          {"checks_not_calling", w.not_calling},
          {"mutants", std::move(mutants)}};
}

}  // namespace

nlohmann::json mutate_lab(const MutationRunOptions& o) {
  const auto t0 = Clock::now();
  RunInput in;
  load_input(o, in);
  const Lab& lab = in.lab;
  // The mutants first: a missing reference file is bad input before any worker starts.
  std::vector<Work> work = plan_mutants(in, o.max_mutants);
  std::size_t total = 0;
  for (const Work& w : work) total += w.mutants.size();

  const fs::path cache_dir = cache_folder(in.root, o.cache_dir);
  WorkFolder folder(cache_dir);
  const fs::path submission_root = folder.path / "submission";
  const fs::path submission_dir = submission_root / lab.name;
  // The whole reference folder (a file an exercise includes too); each exercise's file is then
  // mutated in place and put back when its mutants are done.
  {
    std::error_code ec;
    fs::create_directories(submission_dir, ec);
    fs::copy(in.reference_dir, submission_dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec)
      throw InputError(fmt::format("cannot copy the reference folder for the mutants: {}", ec.message()),
                       in.reference_dir);
  }

  GradeOptions grade_options;
  grade_options.root = in.root;
  grade_options.submission = submission_root;
  grade_options.labs = {lab.name};
  grade_options.seed = o.seed;
  grade_options.cache_dir = cache_dir;
  grade_options.render_timeout_s = o.render_timeout_s;
  grade_options.worker_memory_mb = o.worker_memory_mb;

  // One worker for the reference, one for every mutant, as `grade` has for one submission: a
  // mutant's timeout or crash restarts only the submission worker.
  WorkerOptions wo;
  wo.root = in.root;
  wo.cache_dir = cache_dir;
  wo.display_base = fs::current_path();
  wo.timeout_s = o.render_timeout_s;
  wo.memory_mb = o.worker_memory_mb;
  wo.role = "submission";
  RenderWorker submission_worker(wo);
  wo.timeout_s = std::max(60.0, o.render_timeout_s);
  wo.memory_mb = std::max(WorkerOptions{}.memory_mb, o.worker_memory_mb);
  wo.role = "reference";
  RenderWorker reference_worker(wo);
  submission_worker.prestart();
  reference_worker.prestart();
  SharedRenderStats stats;
  ReferenceRenders reference(lab, in.reference_dir, cache_dir, reference_worker, stats);
  drop_checks_not_calling(work, in, o.seed, reference_worker);

  MutantGrader grader{grade_options, in, submission_dir, submission_root, reference, submission_worker, stats};
  nlohmann::json jexercises = nlohmann::json::array();
  Counts lab_counts;
  std::size_t done = 0, generated_total = 0;
  for (Work& w : work) {
    generated_total += w.generated;
    const std::string original = read_text(in.reference_dir / w.exercise->file);
    std::map<std::string, std::size_t> killed_by, identical_on;
    Counts counts;
    nlohmann::json jmutants = nlohmann::json::array();
    for (std::size_t i = 0; i < w.mutants.size(); ++i) {
      write_text(submission_dir / w.exercise->file, w.mutants[i].source);
      jmutants.push_back(grader.mutant(w, i, counts, killed_by, identical_on));
      if (o.progress)
        o.progress({++done, total, w.exercise->name, jmutants.back()["status"].get<std::string>(),
                    std::chrono::duration<double>(Clock::now() - t0).count()});
    }
    write_text(submission_dir / w.exercise->file, original);  // the next exercise's mutants see the reference here
    lab_counts += counts;
    jexercises.push_back(exercise_json(w, counts, std::move(jmutants), killed_by, identical_on));
  }

  nlohmann::json run = submission_worker.run_record(WorkerOptions{}.backend);
  run.update({{"seed", o.seed},
              {"max_mutants", o.max_mutants},
              {"timeout_s", o.render_timeout_s},
              {"wall_s", std::chrono::duration<double>(Clock::now() - t0).count()},
              {"reference_worker_starts", reference_worker.starts()},
              {"submission_worker_starts", submission_worker.starts()},
              {"crash_retries", grader.crash_retries}});
  return {{"schema", kMutateSchema},
          {"lab", lab.name},
          {"title", lab.title},
          {"score", score_json(lab_counts.killed, lab_counts.killed + lab_counts.survived)},
          {"counts", lab_counts.json()},
          {"generated", generated_total},
          {"exercises", jexercises},
          {"run", run}};
}

}  // namespace shadelab
