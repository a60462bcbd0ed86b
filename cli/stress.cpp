// `shadelab stress LAB`: each [[stress]] of the lab swept over its extreme inputs; per input the
// NaN/Inf counts, the error against double precision and the first value that breaks down.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include <ctime>

#include "shadelab/error.hpp"
#include "shadelab/stress.hpp"
#include "shadelab/text.hpp"
#include "shadelab/util.hpp"
#include "options.hpp"
#include "verbs.hpp"

namespace shadelab::cli {
namespace fs = std::filesystem;

namespace {
struct StressArgs {
  std::string lab, submission, json_file, root = ".", cache_dir;
  std::vector<std::string> names;
  double timeout_s = 10.0;
  std::string backend = "osmesa";
};
}  // namespace

void add_stress_verb(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<StressArgs>();
  CLI::App* cmd = app.add_subcommand("stress", "sweep each exercise over extreme inputs: NaN/Inf and float breakdown");
  cmd->add_option("lab", a->lab, "lab name")->required()->check(lab_name_validator());
  cmd->add_option("--submission", a->submission, "stress this submission's exercises (folder of lab folders)");
  cmd->add_option("--json", a->json_file, "write shadelab.stress/1 JSON here");
  cmd->add_option("--stress", a->names, "only the [[stress]] of this name (repeatable)");
  cmd->add_option("--root", a->root, "repository root (default .)");
  cmd->add_option("--cache", a->cache_dir, "cache folder (default ROOT/.shadelab-cache)");
  add_backend_option(cmd, a->backend);
  cmd->add_option("--timeout", a->timeout_s, "a submission render's wall-clock limit in seconds (default 10)")
      ->check(seconds_validator());
  cmd->callback([a, &exit_code] {
    fs::path root = fs::absolute(a->root).lexically_normal();
    std::vector<fs::path> inputs = {root / "labs", root / "reference"};
    if (!a->submission.empty()) inputs.push_back(a->submission);
    check_outputs({{"--json", a->json_file}}, inputs);
    Lab lab = load_lab(root / "labs" / a->lab);
    if (lab.stresses.empty())
      throw InputError(fmt::format("lab {} declares no [[stress]]: add one (labs/SCHEMA.md, \"Stress\")", lab.name),
                       lab.toml_file);
    std::vector<std::string> declared;
    for (auto& s : lab.stresses) declared.push_back(s.name);
    require_declared("--stress", "stress", a->names, declared, lab.name, lab.toml_file);
    const fs::path submission_dir = lab_submission_dir(a->submission, a->lab);
    fs::path cache_dir = a->cache_dir.empty() ? root / ".shadelab-cache" : fs::path(a->cache_dir);
    WorkerOptions wo;
    wo.root = root;
    wo.cache_dir = cache_dir;
    wo.display_base = fs::current_path();
    wo.backend = a->backend;
    wo.timeout_s = 60.0;
    wo.role = "reference";
    RenderWorker reference_worker(wo);
    wo.timeout_s = a->timeout_s;
    wo.role = "submission";
    RenderWorker submission_worker(wo);
    SharedRenderStats stats;
    ReferenceRenders reference(lab, root / "reference" / lab.name, cache_dir, reference_worker, stats);
    std::vector<StressResult> results;
    for (const StressSpec& s : lab.stresses) {
      if (!a->names.empty() && std::find(a->names.begin(), a->names.end(), s.name) == a->names.end()) continue;
      results.push_back(run_stress(reference, s, submission_dir, submission_dir.empty() ? nullptr : &submission_worker));
      fmt::print("{}\n", printable(stress_table(results.back())));
      std::fflush(stdout);
    }
    if (!a->json_file.empty()) {
      std::time_t now = std::time(nullptr);
      std::tm utc{};
      ::gmtime_r(&now, &utc);
      char date[32];
      std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
      nlohmann::json gl = submission_dir.empty() ? reference_worker.gl_info() : submission_worker.gl_info();
      nlohmann::json run = {{"shadelab_version", SHADELAB_VERSION},
                          {"backend", gl.value("backend", a->backend)},
                            {"gl_renderer", gl.value("gl_renderer", "")},
                            {"gl_version", gl.value("gl_version", "")},
                            {"date", date}};
      write_json_atomically(a->json_file, stress_to_json(lab.name, results, run, submission_dir.string()));
    }
    exit_code = 0;
  });
}

}  // namespace shadelab::cli
