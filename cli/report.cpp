// `shadelab report`: grade (or reuse cached grades of) submissions and write the illustrated
// HTML report with VTK plots: DIR/index.html (+ DIR/submissions/<name>.html for a class), and
// the class gradebook DIR/gradebook.csv.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "shadelab/error.hpp"
#include "shadelab/grade.hpp"
#include "shadelab/report.hpp"
#include "shadelab/text.hpp"
#include "options.hpp"
#include "verbs.hpp"

namespace shadelab::cli {
namespace {
namespace fs = std::filesystem;

struct ReportArgs {
  std::vector<std::string> submissions;
  std::vector<std::string> class_dirs;
  std::vector<std::string> grade_jsons;
  std::vector<std::string> bench_jsons, stress_jsons;
  std::vector<std::string> mutate_jsons;  // `shadelab mutate --json` results shown on the report
  std::vector<std::string> labs;
  std::string out_dir = "report/out";
  std::string root = ".";
  std::string cache_dir;
  std::uint64_t seed = 1;
  double timeout_s = 10.0;
  std::size_t memory_mb = 4096;
  std::string backend = "osmesa";
  double budget_s = 0;  // per submission, 0 = none
  std::string hints;    // "" = each lab's [lab] hints
  std::string lang;     // "" = the first lab's [lab] lang
  bool no_plots = false;
  bool quiet = false;  // no progress lines (one per submission); warnings and errors still shown
  bool csv_bom = false;
  int jobs = 2;
};

// One submission of a class: the folder graded and the student it belongs to.
struct ClassMember {
  fs::path dir;      // holds the lab folders (may be deeper than the class folder's entry)
  std::string name;  // the class folder's entry: the student
};

bool is_archive_litter(const std::string& name) { return name == "__MACOSX" || name.front() == '.'; }

// The lab names a submission folder holds one folder of: --lab, else every lab under ROOT/labs.
std::vector<std::string> lab_names(const ReportArgs& args) {
  if (!args.labs.empty()) return args.labs;
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(fs::path(args.root) / "labs", error))
    if (entry.is_directory() && fs::exists(entry.path() / "lab.toml")) names.push_back(entry.path().filename().string());
  return names;
}

// One language per page: --lang, else the [lab] lang of the first lab graded (sorted by name), and
// the submissions are graded in it too, so that titles and messages match the headings.
Lang report_lang(const ReportArgs& args) {
  if (!args.lang.empty()) return parse_lang(args.lang).value_or(Lang::en);
  std::vector<std::string> labs = lab_names(args);
  std::sort(labs.begin(), labs.end());
  if (labs.empty() || !fs::exists(fs::path(args.root) / "labs" / labs.front() / "lab.toml")) return Lang::en;
  return load_lab(fs::path(args.root) / "labs" / labs.front()).lang;  // a bad lab.toml is exit 2 here already
}

bool holds_a_lab(const fs::path& dir, const std::vector<std::string>& labs) {
  for (const auto& lab : labs)
    if (fs::is_directory(dir / lab)) return true;
  return labs.empty();
}

// A class folder holds one submission per subfolder (each with one folder per lab), as an
// unpacked archive really arrives: macOS's __MACOSX/ and hidden entries (.DS_Store, .git) are
// skipped, a submission wrapped in one more folder (zoe_zip/zoe/parallax) is found inside it,
// a folder with no lab folder is left out. Each of those is a line in `warnings`.
std::vector<ClassMember> class_members(const fs::path& class_dir, const std::vector<std::string>& labs,
                                       std::vector<std::string>& warnings) {
  if (!fs::is_directory(class_dir))
    throw InputError("no such class folder; give a folder with one submission folder per student", class_dir);
  std::vector<ClassMember> members;
  std::vector<std::string> litter, not_folders;
  std::vector<fs::path> entries;
  for (const auto& entry : fs::directory_iterator(class_dir)) entries.push_back(entry.path());
  std::sort(entries.begin(), entries.end());
  for (const auto& path : entries) {
    const std::string name = path.filename().string();
    if (is_archive_litter(name)) {
      litter.push_back(name);
      continue;
    }
    if (!fs::is_directory(path)) {
      not_folders.push_back(name);
      continue;
    }
    // Down through folders that hold exactly one folder (what zipping a folder adds), at most 3.
    fs::path dir = path;
    for (int depth = 0; depth < 3 && !holds_a_lab(dir, labs); ++depth) {
      std::vector<fs::path> inner;
      for (const auto& e : fs::directory_iterator(dir))
        if (e.is_directory() && !is_archive_litter(e.path().filename().string())) inner.push_back(e.path());
      if (inner.size() != 1) break;
      dir = inner.front();
    }
    if (!holds_a_lab(dir, labs)) {
      warnings.push_back(fmt::format("{}: no lab folder ({}/ ...) in it: not graded; put the lab folders directly "
                                     "in the student's folder",
                                     printable(path.string()), labs.empty() ? "LAB" : labs.front()));
      continue;
    }
    if (dir != path)
      warnings.push_back(fmt::format("{}: the submission is nested one folder deeper, graded {} as student {}",
                                     printable(path.string()), printable(fs::relative(dir, class_dir).string()),
                                     printable(name)));
    members.push_back({dir, name});
  }
  auto list = [](const std::vector<std::string>& names) {
    std::string text;
    for (const auto& n : names) text += (text.empty() ? "" : ", ") + printable(n);
    return text;
  };
  if (!litter.empty())
    warnings.push_back(fmt::format("{}: skipped archive litter and hidden entries (not students): {}",
                                   printable(class_dir.string()), list(litter)));
  if (!not_folders.empty())
    warnings.push_back(fmt::format("{}: skipped files that are not submission folders: {}",
                                   printable(class_dir.string()), list(not_folders)));
  if (members.empty()) throw InputError("the class folder has no submission folders", class_dir);
  return members;
}

int run_report(const ReportArgs& args) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  // Before any grading: -o inside a class folder would add a "student" to it, inside a
  // submission or labs/ it would change what is graded.
  std::vector<fs::path> inputs = {fs::path(args.root) / "labs", fs::path(args.root) / "reference"};
  const Lang lang = report_lang(args);
  inputs.insert(inputs.end(), args.submissions.begin(), args.submissions.end());
  inputs.insert(inputs.end(), args.class_dirs.begin(), args.class_dirs.end());
  inputs.insert(inputs.end(), args.grade_jsons.begin(), args.grade_jsons.end());
  inputs.insert(inputs.end(), args.mutate_jsons.begin(), args.mutate_jsons.end());
  if (args.submissions.empty() && args.class_dirs.empty() && args.grade_jsons.empty()) inputs.push_back("student");
  check_outputs({{"-o", args.out_dir, true}}, inputs);
  // Read before grading: a bad --bench-json costs no grading time.
  std::vector<std::pair<fs::path, nlohmann::json>> benches;
  for (const auto& file : args.bench_jsons) benches.emplace_back(file, report::load_bench_json(file));
  std::vector<nlohmann::json> stresses;
  for (const auto& file : args.stress_jsons) stresses.push_back(report::load_stress_json(file));
  // Read before any grading: a wrong file costs nothing.
  std::vector<nlohmann::json> mutations;
  for (const auto& file : args.mutate_jsons) mutations.push_back(report::load_mutate_json(file));
  std::vector<std::string> warnings;
  std::vector<ClassMember> members;
  for (const auto& dir : args.submissions) members.push_back({dir, ""});
  const std::vector<std::string> labs = args.class_dirs.empty() ? std::vector<std::string>{} : lab_names(args);
  for (const auto& class_dir : args.class_dirs)
    for (auto& member : class_members(class_dir, labs, warnings)) members.push_back(std::move(member));
  if (members.empty() && args.grade_jsons.empty()) members.push_back({"student", ""});

  std::vector<report::SubmissionResult> results;
  for (const auto& json_file : args.grade_jsons) {
    results.push_back(report::load_grade_json(json_file));
    // Reused only while its inputs are what they were: a stale grade is refused, never shown.
    const GradeResult& grade = results.back().grade;
    if (!grade.run.inputs.empty() && !grade.run.root.empty() && !grade.submission.empty()) {
      const fs::path root = grade.run.root;
      const std::string now = content_fingerprint({fs::path(grade.submission), root / "labs", root / "reference"});
      if (now != grade.run.inputs)
        throw InputError("this grade was made from other inputs (the submission, labs/ or reference/ changed since): "
                         "run `shadelab grade --json` again, or leave --grade-json out to grade here",
                         json_file);
    }
    if (!args.quiet) fmt::print("report: reused the grade in {} (not graded again)\n", json_file);
  }
  // Grade `jobs` submissions at a time (each runs its own reference and submission workers), in order of the
  // folders; one that fails to grade is reported and left out, the others still make the report.
  // Page and data folder names: the student's name, made unique when two collide once slugged or
  // case-folded (Zoe and zoe, "x y" and "x-y": one file on a case-insensitive disk) by the
  // parent's name when the parents differ, else a counter; each collision is a warning.
  std::vector<fs::path> submission_dirs;
  std::vector<std::string> names;
  std::map<std::string, std::pair<std::string, fs::path>> taken;  // key -> (name, folder)
  auto key = [](const std::string& n) { return collision_key(n); };
  for (const auto& member : members) {
    const fs::path& dir = member.dir;
    std::string name = member.name.empty() ? dir.filename().string() : member.name;
    if (name.empty()) name = fs::absolute(dir).lexically_normal().parent_path().filename().string();
    const std::string wanted = name;
    if (auto clash = taken.find(key(name)); clash != taken.end()) {
      const fs::path other_parent = clash->second.second.parent_path(), parent = dir.parent_path();
      if (!parent.filename().empty() && parent.filename() != other_parent.filename() && !member.name.size())
        name = parent.filename().string() + "-" + name;
      for (int n = 2; taken.count(key(name)); ++n) name = fmt::format("{}-{}", wanted, n);
      warnings.push_back(fmt::format("{} and {} have names that collide ({} and {}): reported as {} and {}",
                                     printable(clash->second.second.string()), printable(dir.string()),
                                     printable(clash->second.first), printable(wanted), printable(clash->second.first),
                                     printable(name)));
    }
    taken[key(name)] = {name, dir};
    submission_dirs.push_back(dir);
    names.push_back(name);
  }
  for (const auto& w : warnings) fmt::print(stderr, "report: warning: {}\n", w);
  std::vector<std::optional<report::SubmissionResult>> graded(submission_dirs.size());
  std::vector<std::string> errors;
  std::vector<std::string> grade_errors(submission_dirs.size());  // per folder, for the gradebook
  std::mutex print_mutex;
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < submission_dirs.size(); i = next++) {
      const fs::path& dir = submission_dirs[i];
      report::GradeCacheOptions options;
      options.grade.root = args.root;
      options.grade.submission = dir;
      options.grade.labs = args.labs;
      options.grade.seed = args.seed;
      options.grade.cache_dir = args.cache_dir;
      options.grade.render_timeout_s = args.timeout_s;
      options.grade.worker_memory_mb = args.memory_mb;
      options.grade.backend = args.backend;
      options.grade.budget_s = args.budget_s;
      options.grade.hints = args.hints;
      // Submissions graded side by side use the cores already: no worker renders ahead.
      options.grade.submission_workers = args.jobs > 1 ? 1 : 0;
      options.grade.lang = lang;
      options.data_dir = fs::path(args.out_dir) / "data";
      options.name = names[i];
      const auto t0 = Clock::now();
      bool reused = false;
      try {
        graded[i] = report::grade_with_cache(options, &reused);
        std::lock_guard lock(print_mutex);
        if (!args.quiet) {
          fmt::print("report: {} {} ({:.1f} s)\n", reused ? "reused the cached grade of" : "graded", dir.string(),
                     std::chrono::duration<double>(Clock::now() - t0).count());
          std::fflush(stdout);  // piped, one line per submission as it finishes
        }
      } catch (const InputError& e) {
        std::lock_guard lock(print_mutex);
        errors.push_back(fmt::format("{}: {}", dir.string(), e.located()));
        grade_errors[i] = "could not be graded: " + e.located();
      } catch (const std::exception& e) {
        std::lock_guard lock(print_mutex);
        errors.push_back(fmt::format("{}: internal error: {}", dir.string(), e.what()));
        grade_errors[i] = fmt::format("could not be graded: internal error: {}", e.what());
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < std::max(1, args.jobs); ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  // The gradebook lists every student, those that could not be graded too (empty cells, a note).
  std::vector<GradebookEntry> gradebook;
  for (auto& r : results) gradebook.push_back({r.name, r.grade, ""});
  for (std::size_t i = 0; i < graded.size(); ++i)
    gradebook.push_back({names[i], graded[i] ? std::optional<GradeResult>(graded[i]->grade) : std::nullopt,
                         grade_errors[i]});
  for (auto& g : graded)
    if (g) results.push_back(std::move(*g));
  for (auto& e : errors) {
    fmt::print(stderr, "report: could not grade {}\n", printable(e));
    warnings.push_back("could not grade " + printable(e));
  }
  if (results.empty()) throw InputError("no submission could be graded (see the messages above)");

  report::ReportOptions options;
  options.out_dir = args.out_dir;
  options.benches = benches;
  options.stresses = stresses;
  options.plots = !args.no_plots;
  options.log = &std::cout;
  options.warnings = warnings;
  options.mutations = mutations;
  options.lang = lang;
  report::ReportSummary summary = report::write_report(results, options);
  const fs::path gradebook_file = fs::path(args.out_dir) / "gradebook.csv";
  write_text_atomically(gradebook_file, class_gradebook_csv(gradebook, args.csv_bom));
  fmt::print("report: wrote {} ({} student{})\n", gradebook_file.string(), gradebook.size(),
             gradebook.size() == 1 ? "" : "s");
  fmt::print("report: wrote {} ({} page{}, {}/{} plots, {:.1f} s)\n", summary.index.string(), summary.pages.size(),
             summary.pages.size() == 1 ? "" : "s", summary.plots_made, summary.plots_requested,
             std::chrono::duration<double>(Clock::now() - start).count());
  return int(errors.empty() ? ExitCode::ok : ExitCode::failure);
}

}  // namespace

void add_report_verb(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report", "write the illustrated HTML report (pictures, heat maps, VTK plots)");
  cmd->add_option("--submission", args->submissions, "submission folder (repeatable; default: student)");
  cmd->add_option("--class", args->class_dirs, "folder with one submission folder per student (repeatable)");
  cmd->add_option("--grade-json", args->grade_jsons,
                  "a saved grade result (shadelab grade --json --images) to report without grading (repeatable)");
  cmd->add_option("--bench-json", args->bench_jsons,
                  "a saved bench result (shadelab bench --json): its plots and tables on the index page (repeatable)");
  cmd->add_option("--stress-json", args->stress_jsons,
                  "a saved stress result (shadelab stress --json): what breaks where, its plots and tables on the "
                  "index page (repeatable)");
  cmd->add_option("--mutate-json", args->mutate_jsons,
                  "a `shadelab mutate --json` result: its scores on index.html, its mutants on mutation.html, "
                  "which quotes the reference (repeatable)");
  cmd->add_option("--lab", args->labs, "lab to report (repeatable; default: every lab)")->check(lab_name_validator());
  cmd->add_option("-o,--out", args->out_dir, "output folder: index.html, submissions/, data/ (default report/out)");
  cmd->add_option("--seed", args->seed, "seed of the random views (default 1)")->check(unsigned_validator());
  cmd->add_option("--root", args->root, "repository root holding labs/ and reference/ (default .)");
  cmd->add_option("--cache", args->cache_dir, "render cache folder (default ROOT/.shadelab-cache)");
  cmd->add_option("--timeout", args->timeout_s, "wall-clock limit per render in seconds (default 10)")
      ->check(seconds_validator());
  add_backend_option(cmd, args->backend);
  add_lang_option(cmd, args->lang);
  cmd->add_option("--memory-mb", args->memory_mb,
                  fmt::format("memory limit of each render process (default 4096, at least {} here)",
                              worker_memory_floor_mb()))
      ->check(memory_validator());
  cmd->add_option("--budget", args->budget_s,
                  "wall-clock budget of each submission in seconds: past it, its remaining checks are timeout "
                  "(default 0 = none)");
  cmd->add_option("--hints", args->hints,
                  "what a failing check discloses: none, diagnosis (the known mistake) or full (also the formula "
                  "hint); default: each lab's [lab] hints")
      ->check(CLI::IsMember({"none", "diagnosis", "full"}));
  cmd->add_option("--jobs", args->jobs, "submissions graded at the same time (default 2)");
  cmd->add_flag("--quiet", args->quiet, "no progress line per submission (warnings and errors are still printed)");
  cmd->add_flag("--csv-bom", args->csv_bom, "start gradebook.csv with a UTF-8 byte order mark (Excel then shows accents)");
  cmd->add_flag("--no-plots", args->no_plots, "leave the VTK plots out (no Xvfb, no shadelab-plot)");
  cmd->callback([args, &exit_code] { exit_code = run_report(*args); });
}

}  // namespace shadelab::cli
