// `shadelab bench LAB`: run time against error for the techniques lab.toml declares in [[bench]]
// (a table per bench, JSON shadelab.bench/1, CSV); --submission adds the student's versions.
// --grading benches the grader instead: the reference and the known mistakes graded at several
// resolutions and view counts (shadelab/grading_bench.hpp, JSON shadelab.grading-bench/1).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "shadelab/error.hpp"
#include "shadelab/grading_bench.hpp"
#include "shadelab/study.hpp"
#include "shadelab/text.hpp"
#include "shadelab/util.hpp"
#include "options.hpp"
#include "verbs.hpp"

namespace shadelab::cli {
namespace fs = std::filesystem;

namespace {

struct BenchArgs {
  std::string lab, submission, json_file, csv_file, root = ".", cache_dir;
  std::vector<std::string> benches, mistakes;
  std::vector<int> size, resolutions, view_counts;
  bool grading = false, quiet = false;
  int warmup = -1, repeats = -1;
  double timeout_s = 10.0;
  std::string backend = "osmesa";
};

}  // namespace

void add_bench_verb(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "time each technique of a lab's [[bench]] against its error");
  cmd->add_option("lab", a->lab, "lab name")->required()->check(lab_name_validator());
  cmd->add_option("--submission", a->submission, "also bench this submission's exercises (folder of lab folders)");
  cmd->add_option("--json", a->json_file, "write shadelab.bench/1 JSON here");
  cmd->add_option("--csv", a->csv_file, "write one CSV row per point here");
  cmd->add_option("--bench", a->benches, "only the [[bench]] of this name (repeatable)");
  cmd->add_option("--warmup", a->warmup, "untimed frames per point (default: lab.toml's, else 2)")
      ->check(CLI::Range(0, 100));
  cmd->add_option("--repeats", a->repeats,
                  "timed frames per point (default: lab.toml's, else 7); with --grading: timed grades of the "
                  "reference per setting (default 3)")
      ->check(CLI::Range(1, 1000));
  cmd->add_flag("--grading", a->grading,
                "bench the grading instead: the reference and the lab's known mistakes graded at several "
                "resolutions and view counts (time, mistakes caught)");
  cmd->add_option("--resolutions", a->resolutions, "with --grading: square render sides (default 64 96 128 192 256)")
      ->delimiter(',');
  cmd->add_option("--view-counts", a->view_counts,
                  "with --grading: the first N views of each check, 0 = all (default 1 2 4 0)")
      ->delimiter(',');
  cmd->add_option("--mistake", a->mistakes, "with --grading: only the known mistakes matching this glob (repeatable)");
  cmd->add_flag("-q,--quiet", a->quiet, "with --grading: no progress on stderr");
  cmd->add_option("--size", a->size, "width height of every render (default: lab.toml's)")
      ->expected(2)
      ->check(size_validator());
  cmd->add_option("--root", a->root, "repository root (default .)");
  cmd->add_option("--cache", a->cache_dir, "cache folder (default ROOT/.shadelab-cache)");
  add_backend_option(cmd, a->backend);
  cmd->add_option("--timeout", a->timeout_s, "a submission render's wall-clock limit in seconds (default 10)")
      ->check(seconds_validator());
  cmd->callback([a, &exit_code] {
    fs::path root = fs::absolute(a->root).lexically_normal();
    std::vector<fs::path> inputs = {root / "labs", root / "reference"};
    if (!a->submission.empty()) inputs.push_back(a->submission);
    check_outputs({{"--json", a->json_file}, {"--csv", a->csv_file}}, inputs);
    if (a->grading) {
      for (const auto& [flag, set] : {std::pair<const char*, bool>{"--csv", !a->csv_file.empty()},
                                      {"--submission", !a->submission.empty()},
                                      {"--bench", !a->benches.empty()},
                                      {"--warmup", a->warmup >= 0},
                                      {"--size", !a->size.empty()}})
        if (set)
          throw InputError(fmt::format("{} does not apply to bench --grading (it grades the reference and the "
                                       "lab's known mistakes; use --resolutions and --view-counts)",
                                       flag));
      GradingBenchOptions go;
      go.root = root;
      go.cache_dir = a->cache_dir;
      go.lab = a->lab;
      go.backend = a->backend;
      go.resolutions = a->resolutions;
      go.view_counts = a->view_counts;
      if (a->repeats > 0) go.repeats = a->repeats;
      go.mistakes = a->mistakes;
      go.render_timeout_s = std::max(a->timeout_s, 30.0);
      if (!a->quiet) go.progress = [](const std::string& line) { fmt::print(stderr, "{}\n", printable(line)); };
      GradingBenchResult result = run_grading_bench(go);
      fmt::print("{}", printable(grading_bench_table(result)));
      if (!a->json_file.empty()) write_json_atomically(a->json_file, grading_bench_to_json(result));
      exit_code = 0;
      return;
    }
    if (!a->resolutions.empty() || !a->view_counts.empty() || !a->mistakes.empty())
      throw InputError("--resolutions, --view-counts and --mistake go with --grading (bench the grading)");
    StudySessionOptions so;
    so.root = root;
    so.cache_dir = a->cache_dir;
    so.lab = a->lab;
    so.backend = a->backend;
    so.optimise_shader_code = true;  // frames are timed: the code a real frame would run
    so.reference_timeout_s = 120.0;  // the reference is trusted; a slow frame on a loaded machine is no error
    so.submission_timeout_s = a->timeout_s;
    StudySession study(so);
    const Lab& lab = study.lab;
    if (lab.benches.empty())
      throw InputError(fmt::format("lab {} declares no [[bench]]: add one (labs/SCHEMA.md, \"Bench\")", lab.name),
                       lab.toml_file);
    std::vector<std::string> declared;
    for (auto& b : lab.benches) declared.push_back(b.name);
    require_declared("--bench", "bench", a->benches, declared, lab.name, lab.toml_file);
    const fs::path submission_dir = lab_submission_dir(a->submission, a->lab);

    BenchOptions options;
    if (a->warmup >= 0) options.warmup = a->warmup;
    if (a->repeats >= 0) options.repeats = a->repeats;
    if (a->size.size() == 2) options.resolution = std::array<int, 2>{a->size[0], a->size[1]};
    options.submission_dir = submission_dir;
    options.submission_worker = submission_dir.empty() ? nullptr : &study.submission_worker;
    std::vector<BenchResult> results;
    for (const BenchSpec& spec : lab.benches) {
      if (!a->benches.empty() && std::find(a->benches.begin(), a->benches.end(), spec.name) == a->benches.end())
        continue;
      results.push_back(run_bench(study.reference, study.reference_worker, spec, options, study.stats));
      fmt::print("{}\n", printable(bench_table(results.back())));
      std::fflush(stdout);
    }
    nlohmann::json run = study.reference_worker.run_record(a->backend);
    run["timing"] = "wall: glFinish-bounded per frame; gl: GL_TIME_ELAPSED queries";
    if (!a->json_file.empty())
      write_json_atomically(a->json_file, bench_to_json(lab.name, results, run, submission_dir.string()));
    if (!a->csv_file.empty()) write_text_atomically(a->csv_file, bench_to_csv(lab.name, results));
    exit_code = 0;
  });
}

}  // namespace shadelab::cli
