// `shadelab stress LAB`: each [[stress]] of the lab swept over its extreme inputs; per input the
// NaN/Inf counts, the error against double precision and the first value that breaks down.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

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
    StudySessionOptions so;
    so.root = root;
    so.cache_dir = a->cache_dir;
    so.lab = a->lab;
    so.backend = a->backend;
    so.submission_timeout_s = a->timeout_s;
    StudySession study(so);
    const Lab& lab = study.lab;
    if (lab.stresses.empty())
      throw InputError(fmt::format("lab {} declares no [[stress]]: add one (labs/SCHEMA.md, \"Stress\")", lab.name),
                       lab.toml_file);
    std::vector<std::string> declared;
    for (auto& s : lab.stresses) declared.push_back(s.name);
    require_declared("--stress", "stress", a->names, declared, lab.name, lab.toml_file);
    const fs::path submission_dir = lab_submission_dir(a->submission, a->lab);
    RenderWorker* submission_worker = submission_dir.empty() ? nullptr : &study.submission_worker;
    std::vector<StressResult> results;
    for (const StressSpec& s : lab.stresses) {
      if (!a->names.empty() && std::find(a->names.begin(), a->names.end(), s.name) == a->names.end()) continue;
      results.push_back(run_stress(study.reference, s, submission_dir, submission_worker));
      fmt::print("{}\n", printable(stress_table(results.back())));
      std::fflush(stdout);
    }
    if (!a->json_file.empty()) {
      RenderWorker& worker = submission_worker ? *submission_worker : study.reference_worker;
      write_json_atomically(a->json_file,
                            stress_to_json(lab.name, results, worker.run_record(a->backend), submission_dir.string()));
    }
    exit_code = 0;
  });
}

}  // namespace shadelab::cli
