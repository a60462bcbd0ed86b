// `shadelab bench --grading LAB`: the harness benched on itself. The lab's reference and its
// known mistakes ([[mistakes]]) are graded at several render resolutions and view counts; per
// setting, what a grade costs (the reference's, median of repeats) and how many mistakes are
// still caught (each loses points on every check it lists) — the evidence for the defaults.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shadelab/lab.hpp"
#include "shadelab/study.hpp"

namespace shadelab {

// One way of grading: the image checks' resolution and how many of each check's views are kept.
struct GradingSetting {
  int resolution = 0;  // square side of every check that takes the lab's resolution (probes keep theirs)
  int view_count = 0;  // the first N views of each check (named, then random; each with all its
                       // parameter sets); 0 = all of them
  bool is_default = false;  // the lab's own resolution and every view
};

struct GradingBenchOptions {
  std::filesystem::path root = ".", cache_dir;  // cache: default ROOT/.shadelab-cache
  std::string lab, backend = "osmesa";
  // The settings are a cross through the default: each resolution with every view, and each
  // view count at the lab's resolution (the default once). Empty: 64 96 128 192 256 / 1 2 4 all.
  std::vector<int> resolutions, view_counts;
  int repeats = 3;                     // timed grades of the reference per setting
  std::vector<std::string> mistakes;   // fnmatch globs on mistake names (empty: every one)
  std::uint64_t seed = 1;
  double render_timeout_s = 30.0;
  std::function<void(const std::string&)> progress;  // one line per step (stderr)
};

// A known mistake graded at one setting: the checks it lists where it loses points, and where not.
struct MistakeOutcome {
  std::string name, exercise;
  std::vector<std::string> lost, kept;  // lost: points < max on that check
  bool caught() const { return kept.empty() && !lost.empty(); }
};

struct GradingSettingResult {
  GradingSetting setting;
  TimeSummary grade_ms;              // wall time of one grade of the reference (every check), no cache
  int renders = 0;                   // submission renders in one such grade
  double reference_score = 0, reference_max = 0;
  bool reference_full_marks = false;  // every check passes with all its points
  std::vector<std::string> reference_lost;  // checks where the reference does not
  std::vector<MistakeOutcome> mistakes;
  double mistakes_ms = 0;            // grading every mistake once, in all
  int caught() const;
  int caught_any() const;            // losing points on at least one listed check
  int pairs() const, pairs_lost() const;
};

struct GradingBenchResult {
  std::string lab, title;
  std::array<int, 2> lab_resolution{0, 0};
  std::vector<GradingSettingResult> settings;
  nlohmann::json run;  // shadelab_version, backend, gl_renderer, date, repeats, seed, wall_s
};

// The settings of `options` for `lab`, the default first.
std::vector<GradingSetting> grading_settings(const Lab& lab, const GradingBenchOptions& options);
// `lab` as graded at `setting`: checks at its resolution, with only its first views.
Lab lab_at_setting(const Lab& lab, const GradingSetting& setting);

// Grades the reference `repeats` times and every selected mistake once at each setting, all on
// one reference and one submission worker (as mutate does). Throws InputError for bad options.
GradingBenchResult run_grading_bench(const GradingBenchOptions& options);

// "shadelab.grading-bench/1" (README "Benching the grading").
nlohmann::json grading_bench_to_json(const GradingBenchResult& result);
// The table `shadelab bench --grading` prints.
std::string grading_bench_table(const GradingBenchResult& result);

}  // namespace shadelab
