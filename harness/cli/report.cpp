// `shadelab report`: grade (or reuse cached grades of) submissions and write the illustrated
// HTML report with VTK plots: DIR/index.html (+ DIR/submissions/<name>.html for a class), and
// the class gradebook DIR/gradebook.csv.
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <filesystem>
#include <iostream>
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
  std::vector<std::string> labs;
  std::string out_dir = "report/out";
  std::string root = ".";
  std::string cache_dir;
  std::uint64_t seed = 1;
  double timeout_s = 10.0;
  bool no_plots = false;
  bool csv_bom = false;
  int jobs = 2;
};

// A class folder holds one submission per subfolder (each with one folder per lab).
std::vector<fs::path> class_members(const fs::path& class_dir) {
  if (!fs::is_directory(class_dir))
    throw InputError("no such class folder; give a folder with one submission folder per student", class_dir);
  std::vector<fs::path> members;
  for (const auto& entry : fs::directory_iterator(class_dir))
    if (entry.is_directory() && entry.path().filename().string().front() != '.') members.push_back(entry.path());
  std::sort(members.begin(), members.end());
  if (members.empty()) throw InputError("the class folder has no submission folders", class_dir);
  return members;
}

int run_report(const ReportArgs& args) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  // Before any grading: -o inside a class folder would add a "student" to it, inside a
  // submission or labs/ it would change what is graded.
  std::vector<fs::path> inputs = {fs::path(args.root) / "labs", fs::path(args.root) / "reference"};
  inputs.insert(inputs.end(), args.submissions.begin(), args.submissions.end());
  inputs.insert(inputs.end(), args.class_dirs.begin(), args.class_dirs.end());
  inputs.insert(inputs.end(), args.grade_jsons.begin(), args.grade_jsons.end());
  if (args.submissions.empty() && args.class_dirs.empty() && args.grade_jsons.empty()) inputs.push_back("student");
  check_outputs({{"-o", args.out_dir, true}}, inputs);
  std::vector<fs::path> submission_dirs(args.submissions.begin(), args.submissions.end());
  for (const auto& class_dir : args.class_dirs)
    for (auto& member : class_members(class_dir)) submission_dirs.push_back(member);
  if (submission_dirs.empty() && args.grade_jsons.empty()) submission_dirs.push_back("student");

  std::vector<report::SubmissionResult> results;
  for (const auto& json_file : args.grade_jsons) results.push_back(report::load_grade_json(json_file));
  // Grade `jobs` submissions at a time (each runs its own two render workers), in order of the
  // folders; one that fails to grade is reported and left out, the others still make the report.
  // Page and data folder names: the folder name, made unique (a/student and b/student, or
  // "x y" and "x-y", which would share a slug) by the parent's name and then a counter.
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (const auto& dir : submission_dirs) {
    std::string name = dir.filename().string();
    if (name.empty()) name = fs::absolute(dir).lexically_normal().parent_path().filename().string();
    auto key = [](const std::string& n) {
      std::string k;
      for (char c : n) k += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '-';
      return k;
    };
    if (taken.count(key(name)) && !dir.parent_path().filename().empty())
      name = dir.parent_path().filename().string() + "-" + name;
    for (int n = 2; taken.count(key(name)); ++n) name = fmt::format("{}-{}", dir.filename().string(), n);
    taken.insert(key(name));
    names.push_back(name);
  }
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
      options.data_dir = fs::path(args.out_dir) / "data";
      options.name = names[i];
      const auto t0 = Clock::now();
      bool reused = false;
      try {
        graded[i] = report::grade_with_cache(options, &reused);
        std::lock_guard lock(print_mutex);
        fmt::print("report: {} {} ({:.1f} s)\n", reused ? "reused the cached grade of" : "graded", dir.string(),
                   std::chrono::duration<double>(Clock::now() - t0).count());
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
    gradebook.push_back({names[i], graded[i] ? graded[i]->grade : nlohmann::json(), grade_errors[i]});
  for (auto& g : graded)
    if (g) results.push_back(std::move(*g));
  for (auto& e : errors) fmt::print(stderr, "report: could not grade {}\n", printable(e));
  if (results.empty()) throw InputError("no submission could be graded (see the messages above)");

  report::ReportOptions options;
  options.out_dir = args.out_dir;
  options.plots = !args.no_plots;
  options.log = &std::cout;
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
  cmd->add_option("--lab", args->labs, "lab to report (repeatable; default: every lab)")->check(lab_name_validator());
  cmd->add_option("-o,--out", args->out_dir, "output folder: index.html, submissions/, data/ (default report/out)");
  cmd->add_option("--seed", args->seed, "seed of the random views (default 1)")->check(unsigned_validator());
  cmd->add_option("--root", args->root, "repository root holding labs/ and reference/ (default .)");
  cmd->add_option("--cache", args->cache_dir, "render cache folder (default ROOT/.shadelab-cache)");
  cmd->add_option("--timeout", args->timeout_s, "wall-clock limit per render in seconds (default 10)")
      ->check(seconds_validator());
  cmd->add_option("--jobs", args->jobs, "submissions graded at the same time (default 2)");
  cmd->add_flag("--csv-bom", args->csv_bom, "start gradebook.csv with a UTF-8 byte order mark (Excel then shows accents)");
  cmd->add_flag("--no-plots", args->no_plots, "leave the VTK plots out (no Xvfb, no shadelab-plot)");
  cmd->callback([args, &exit_code] { exit_code = run_report(*args); });
}

}  // namespace shadelab::cli
