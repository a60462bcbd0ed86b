// The illustrated report: grade results (shadelab/results.hpp, their JSON + PNGs) -> self-contained HTML
// pages with VTK plots made by the separate shadelab-plot executable (under Xvfb if needed).
#pragma once
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "shadelab/grade.hpp"
#include "shadelab/results.hpp"

namespace shadelab::report {

// One graded submission as the report reads it.
struct SubmissionResult {
  std::string name;                            // page name: submissions/<name>.html
  GradeResult grade;
  std::filesystem::path image_dir;             // the grade's image paths are relative to this
};

// Reads a saved grade result; its images resolve against the file's own folder (or its
// "image_dir" key, relative to that folder). Throws InputError naming the file.
SubmissionResult load_grade_json(const std::filesystem::path& grade_json, std::string name = {});

// How the report is written.
struct ReportOptions {
  std::filesystem::path out_dir = "report/out";  // gets index.html (+ submissions/, data/plots/)
  std::filesystem::path plot_executable;         // empty: find shadelab-plot (see find_plot_executable)
  bool plots = true;                             // false: no VTK plots at all
  Lang lang = Lang::en;                          // of the pages' headings and status names (--lang)
  double plot_timeout_s = 120.0;                 // wall-clock limit for the plot process
  std::ostream* log = nullptr;                   // one-line notes (Xvfb started, ...); null: std::cerr
  std::vector<std::string> warnings;             // about the inputs (class folder quirks, ungraded
                                                 // folders): shown on the class page, or the only page
  // Saved `shadelab bench --json` results (file, document): plots and tables on the index page.
  std::vector<std::pair<std::filesystem::path, nlohmann::json>> benches;
  // Saved `shadelab stress --json` results ("shadelab.stress/1"): what breaks where, plots, tables.
  std::vector<nlohmann::json> stresses;
  // `shadelab mutate` results ("shadelab.mutate/1"): their scores on index.html, their mutants on
  // mutation.html (which quotes the reference: the instructor's page).
  std::vector<nlohmann::json> mutations;
};

// Reads a saved "shadelab.bench/1" result. Throws InputError naming the file.
nlohmann::json load_bench_json(const std::filesystem::path& bench_json);

// Reads a saved "shadelab.stress/1" result. Throws InputError naming the file.
nlohmann::json load_stress_json(const std::filesystem::path& stress_json);

// Reads a `shadelab mutate --json` result; throws InputError naming the file when it is not one.
nlohmann::json load_mutate_json(const std::filesystem::path& file);

// What was written, and what went wrong on the way (also shown in the pages).
struct ReportSummary {
  std::filesystem::path index;                 // out_dir/index.html
  std::vector<std::filesystem::path> pages;    // every HTML file written
  std::vector<std::string> notes;              // e.g. "Xvfb is missing: plots left out"
  int plots_requested = 0;
  int plots_made = 0;
};

// Writes out_dir/index.html: the submission's page for one submission, else the class page
// linking submissions/<name>.html (each self-contained). Throws InputError on unusable input.
ReportSummary write_report(const std::vector<SubmissionResult>& submissions, const ReportOptions& options);

// shadelab-plot's path: $SHADELAB_PLOT, the build tree's copy, next to this executable, then
// PATH. Empty when none exists.
std::filesystem::path find_plot_executable();

// Grading with a result cache for the report.
struct GradeCacheOptions {
  GradeOptions grade;                          // submission, labs, seed, root...; image_dir is set here
  std::filesystem::path data_dir;              // results go to data_dir/<name>/grade.json + images
  std::string name;                            // empty: the submission folder's name
};
// Reuses data_dir/<name>/grade.json when its key (data_dir/<name>/cache.json) matches: the same
// content of the submission, labs/ and reference/ (a fingerprint of every file, not dates),
// seed, labs, limits, budget and hints, and the grader was not rebuilt since. Otherwise runs
// grade_submission with showcases and sweeps on, into a fresh folder swapped in whole.
// `reused` tells which happened.
SubmissionResult grade_with_cache(const GradeCacheOptions& options, bool* reused = nullptr);

}  // namespace shadelab::report
