// The grading benched: the reference and the known mistakes graded at several resolutions and
// view counts, through the grader's own check orchestration (grading::grade_check) and one pair
// of render workers for the whole run, as mutate grades its mutants.
#include "shadelab/grading_bench.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fnmatch.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "grade/check_grader.hpp"
#include "grade/submission_run.hpp"
#include "shadelab/error.hpp"
#include "shadelab/grade.hpp"
#include "shadelab/lifecycle.hpp"
#include "shadelab/render.hpp"
#include "shadelab/text.hpp"
#include "shadelab/util.hpp"

namespace shadelab {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read this file (lab.toml names it; restore it)", path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw InternalError(fmt::format("cannot write {}", path.string()));
}

// The run's copy of the reference, where each mistake's file is put in turn: removed when the
// run ends; one left by a killed run (its pid is dead) is removed by the next.
struct WorkFolder {
  fs::path path;
  WorkFolder(const fs::path& cache_dir, const fs::path& reference_dir, const std::string& lab) {
    const fs::path parent = cache_dir / "grading-bench";
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) throw InputError(fmt::format("cannot create the bench's work folder: {}", ec.message()), parent);
    remove_stale_leftovers(parent, ".tmp");
    path = parent / fmt::format("run.tmp{}", ::getpid());
    fs::remove_all(path, ec);
    fs::create_directories(path / lab, ec);
    if (!ec) fs::copy(reference_dir, path / lab, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec) throw InputError(fmt::format("cannot copy the reference folder: {}", ec.message()), reference_dir);
  }
  ~WorkFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// The checks a mistake must lose points on (lab.toml's `checks`, else every check of its exercise).
std::vector<const CheckSpec*> targets(const Lab& lab, const MistakeSpec& m) {
  std::vector<const CheckSpec*> out;
  for (const CheckSpec& c : lab.checks)
    if (m.checks.empty() ? c.exercise == m.exercise
                         : std::find(m.checks.begin(), m.checks.end(), c.name) != m.checks.end())
      out.push_back(&c);
  return out;
}

bool loses_points(const CheckResult& r) { return r.points < r.max_points - 1e-9; }

std::string setting_label(const GradingSetting& s) {
  return fmt::format("{}x{}, {}", s.resolution, s.resolution,
                     s.view_count ? fmt::format("{} view{}", s.view_count, s.view_count == 1 ? "" : "s")
                                  : std::string("all views"));
}

}  // namespace

int GradingSettingResult::caught() const {
  return int(std::count_if(mistakes.begin(), mistakes.end(), [](auto& m) { return m.caught(); }));
}
int GradingSettingResult::caught_any() const {
  return int(std::count_if(mistakes.begin(), mistakes.end(), [](auto& m) { return !m.lost.empty(); }));
}
int GradingSettingResult::pairs() const {
  int n = 0;
  for (auto& m : mistakes) n += int(m.lost.size() + m.kept.size());
  return n;
}
int GradingSettingResult::pairs_lost() const {
  int n = 0;
  for (auto& m : mistakes) n += int(m.lost.size());
  return n;
}

std::vector<GradingSetting> grading_settings(const Lab& lab, const GradingBenchOptions& o) {
  std::vector<int> resolutions = o.resolutions.empty() ? std::vector<int>{64, 96, 128, 192, 256} : o.resolutions;
  std::vector<int> counts = o.view_counts.empty() ? std::vector<int>{1, 2, 4, 0} : o.view_counts;
  const int own = lab.resolution[0];
  for (int r : resolutions)
    if (r < 8 || r > 2048) throw InputError(fmt::format("--resolutions {}: give sides between 8 and 2048 pixels", r));
  for (int v : counts)
    if (v < 0 || v > 1000) throw InputError(fmt::format("--view-counts {}: give 0 (all views) or 1 to 1000", v));
  // The lab's own setting is always measured: it is what the others are compared with.
  if (std::find(resolutions.begin(), resolutions.end(), own) == resolutions.end()) resolutions.push_back(own);
  std::sort(resolutions.begin(), resolutions.end());
  resolutions.erase(std::unique(resolutions.begin(), resolutions.end()), resolutions.end());
  std::vector<GradingSetting> out;
  for (int r : resolutions) out.push_back({r, 0, r == own && lab.resolution[1] == own});
  std::sort(counts.begin(), counts.end(), [](int a, int b) { return (a == 0 ? 1 << 30 : a) < (b == 0 ? 1 << 30 : b); });
  counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
  for (int v : counts)
    if (v != 0) out.push_back({own, v, false});
  return out;
}

Lab lab_at_setting(const Lab& lab, const GradingSetting& s) {
  Lab out = lab;
  for (CheckSpec& c : out.checks) {
    if (c.compare == "stress") continue;  // its views are its inputs, its resolution the stress's
    if (!c.resolution) c.resolution = std::array<int, 2>{s.resolution, s.resolution};
    if (s.view_count > 0) {
      const int named = std::min<int>(s.view_count, int(c.views.size()));
      c.views.resize(std::size_t(named));
      c.random_views = std::min(c.random_views, s.view_count - named);
    }
  }
  return out;
}

GradingBenchResult run_grading_bench(const GradingBenchOptions& o) {
  const auto t_run = Clock::now();
  double load_start[3] = {-1, -1, -1};
  ::getloadavg(load_start, 3);  // what else ran: the timings are wall times on shared cores
  const fs::path root = fs::absolute(o.root).lexically_normal();
  if (!fs::is_directory(root / "labs"))
    throw InputError("no labs/ folder here: run shadelab from the repository root or pass --root", root);
  const std::vector<std::string> known = list_labs(root / "labs");
  if (std::find(known.begin(), known.end(), o.lab) == known.end())
    throw InputError(fmt::format("no lab named '{}': give one of {}", printable(o.lab), fmt::join(known, ", ")),
                     root / "labs");
  if (o.repeats < 1 || o.repeats > 100) throw InputError(fmt::format("--repeats {}: give 1 to 100", o.repeats));
  const Lab lab = load_lab(root / "labs" / o.lab);
  const fs::path reference_dir = fs::weakly_canonical(root / "reference" / lab.name);
  if (!fs::is_directory(reference_dir))
    throw InputError("no reference folder for this lab: the bench grades it and its known mistakes", reference_dir);
  std::vector<const MistakeSpec*> mistakes;
  for (const MistakeSpec& m : lab.mistakes)
    if (o.mistakes.empty() || std::any_of(o.mistakes.begin(), o.mistakes.end(), [&](const std::string& g) {
          return ::fnmatch(g.c_str(), m.name.c_str(), 0) == 0;
        }))
      mistakes.push_back(&m);
  for (const std::string& g : o.mistakes)
    if (std::none_of(lab.mistakes.begin(), lab.mistakes.end(),
                     [&](const MistakeSpec& m) { return ::fnmatch(g.c_str(), m.name.c_str(), 0) == 0; })) {
      std::vector<std::string> names;
      for (auto& m : lab.mistakes) names.push_back(m.name);
      throw InputError(fmt::format("--mistake {}: matches no [[mistakes]] entry of lab {} (it has: {})", printable(g),
                                   lab.name, names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "))),
                       lab.toml_file);
    }
  const std::vector<GradingSetting> settings = grading_settings(lab, o);

  const fs::path cache_dir = cache_folder(root, o.cache_dir);
  WorkFolder folder(cache_dir, reference_dir, lab.name);
  const fs::path submission_root = folder.path, submission_dir = folder.path / lab.name;

  WorkerOptions wo;
  wo.root = root;
  wo.cache_dir = cache_dir;
  wo.display_base = fs::current_path();
  wo.backend = o.backend;
  wo.timeout_s = o.render_timeout_s;
  wo.role = "submission";
  RenderWorker submission_worker(wo);
  wo.timeout_s = std::max(60.0, o.render_timeout_s);
  wo.role = "reference";
  RenderWorker reference_worker(wo);
  submission_worker.prestart();
  reference_worker.prestart();

  GradeOptions go;
  go.root = root;
  go.submission = submission_root;
  go.labs = {lab.name};
  go.seed = o.seed;
  go.cache_dir = cache_dir;
  go.render_timeout_s = o.render_timeout_s;
  go.backend = o.backend;
  go.render_cache = false;  // every grade renders: that is what is timed
  GradeOptions go_mistakes = go;
  go_mistakes.hints = "none";  // whether a mistake is caught, not which one it looks like

  auto progress = [&](const std::string& line) {
    if (o.progress) o.progress(fmt::format("[{:6.1f} s] {}", ms_since(t_run) / 1000.0, line));
  };

  GradingBenchResult out;
  out.lab = lab.name;
  out.title = lab.title;
  out.lab_resolution = lab.resolution;
  for (const GradingSetting& setting : settings) {
    const Lab at = lab_at_setting(lab, setting);
    SharedRenderStats stats;
    ReferenceRenders reference(at, reference_dir, cache_dir, reference_worker, stats);
    GradingSettingResult r;
    r.setting = setting;
    // One grade of every check of the reference copy; its wall time, and its result in `last`.
    auto grade_reference = [&](std::vector<CheckResult>& results) {
      grading::SubmissionRun run;
      results.clear();
      const auto t0 = Clock::now();
      for (const CheckSpec& check : at.checks) {
        grading::LabContext context{go,        at,      reference_dir, submission_dir, submission_root,
                                    reference, submission_worker, run, stats};
        results.push_back(grading::grade_check(context, check));
      }
      return ms_since(t0);
    };
    // The first grade renders the reference at this setting into its cache and compiles the
    // programs: a later grade of a class pays neither, so it is not timed.
    progress(fmt::format("{} {}: reference, warm-up", lab.name, setting_label(setting)));
    std::vector<CheckResult> results;
    grade_reference(results);
    std::vector<double> times;
    for (int i = 0; i < o.repeats; ++i) {
      progress(fmt::format("{} {}: reference, grade {}/{}", lab.name, setting_label(setting), i + 1, o.repeats));
      const int renders_before = stats.snapshot().renders;
      times.push_back(grade_reference(results));
      r.renders = stats.snapshot().renders - renders_before;
    }
    r.grade_ms = summarize_times(times);
    r.reference_full_marks = true;
    for (const CheckResult& c : results) {
      r.reference_score += c.points;
      if (!c.bonus) r.reference_max += c.max_points;
      if (c.status != Status::pass || loses_points(c)) {
        r.reference_full_marks = false;
        r.reference_lost.push_back(c.name);
      }
    }
    const auto t_mistakes = Clock::now();
    std::size_t done = 0;
    for (const MistakeSpec* m : mistakes) {
      progress(fmt::format("{} {}: mistake {}/{} {}", lab.name, setting_label(setting), ++done, mistakes.size(), m->name));
      const fs::path file = submission_dir / m->file.filename();
      const std::string original = read_file(reference_dir / m->file.filename());
      write_file(file, read_file(m->file));
      MistakeOutcome outcome{m->name, m->exercise, {}, {}};
      grading::SubmissionRun run;  // per mistake: a hang of one says nothing of the next
      for (const CheckSpec* check : targets(at, *m)) {
        grading::LabContext context{go_mistakes, at,      reference_dir, submission_dir, submission_root,
                                    reference,   submission_worker, run, stats};
        CheckResult c = grading::grade_check(context, *check);
        if (c.status == Status::crash) {  // the worker's, maybe (memory grown): once more on a fresh one
          grading::SubmissionRun again;
          grading::LabContext retry{go_mistakes, at,      reference_dir, submission_dir, submission_root,
                                    reference,   submission_worker, again, stats};
          c = grading::grade_check(retry, *check);
        }
        (loses_points(c) ? outcome.lost : outcome.kept).push_back(check->name);
      }
      write_file(file, original);
      r.mistakes.push_back(std::move(outcome));
    }
    r.mistakes_ms = ms_since(t_mistakes);
    out.settings.push_back(std::move(r));
  }

  double load[3] = {0, 0, 0};
  if (::getloadavg(load, 3) < 1) load[0] = -1;
  out.run = submission_worker.run_record(o.backend);
  out.run.update({{"cores", int(::sysconf(_SC_NPROCESSORS_ONLN))},
                  {"load_average_1min_start", load_start[0]},
                  {"load_average_1min", load[0]},
                  {"repeats", o.repeats},
                  {"seed", o.seed},
                  {"wall_s", ms_since(t_run) / 1000.0},
                  {"reference_worker_starts", reference_worker.starts()},
                  {"submission_worker_starts", submission_worker.starts()}});
  return out;
}

nlohmann::json grading_bench_to_json(const GradingBenchResult& g) {
  using nlohmann::json;
  json settings = json::array();
  for (const GradingSettingResult& r : g.settings) {
    json missed = json::array();
    for (const MistakeOutcome& m : r.mistakes)
      if (!m.caught()) missed.push_back({{"name", m.name}, {"exercise", m.exercise}, {"lost", m.lost}, {"kept", m.kept}});
    const TimeSummary& t = r.grade_ms;
    settings.push_back(
        {{"resolution", r.setting.resolution},
         {"view_count", r.setting.view_count ? json(r.setting.view_count) : json()},
         {"default", r.setting.is_default},
         {"grade_ms", {{"samples", t.samples}, {"median", t.median}, {"p25", t.p25}, {"p75", t.p75}, {"min", t.min}, {"max", t.max}}},
         {"renders", r.renders},
         {"reference", {{"score", r.reference_score}, {"max_score", r.reference_max}, {"full_marks", r.reference_full_marks},
                        {"lost", r.reference_lost}}},
         {"mistakes", {{"graded", r.mistakes.size()}, {"caught", r.caught()}, {"caught_any", r.caught_any()},
                       {"pairs", r.pairs()}, {"pairs_lost", r.pairs_lost()}, {"ms", r.mistakes_ms}, {"missed", missed}}}});
  }
  return {{"schema", "shadelab.grading-bench/1"},
          {"lab", g.lab},
          {"title", g.title},
          {"lab_resolution", g.lab_resolution},
          {"run", g.run},
          {"settings", settings}};
}

std::string grading_bench_table(const GradingBenchResult& g) {
  const std::size_t mistakes = g.settings.empty() ? 0 : g.settings.front().mistakes.size();
  std::string out = fmt::format(
      "grading bench {} — the reference graded {} time(s) per setting after a warm-up (no submission cache), "
      "{} known mistake(s) once each; * = the lab's default\n",
      g.lab, g.run.value("repeats", 0), mistakes);
  out += fmt::format("  {:<10} {:>5} {:>10} {:>15} {:>7} {:>9} {:>7} {:>8} {:>11} {:>12}\n", "resolution", "views",
                     "grade ms", "p25–p75", "renders", "reference", "caught", "any lost", "checks lost", "mistakes s");
  for (const GradingSettingResult& r : g.settings) {
    out += fmt::format(
        "{} {:<10} {:>5} {:>10.0f} {:>15} {:>7} {:>9} {:>7} {:>8} {:>11} {:>12.1f}\n", r.setting.is_default ? '*' : ' ',
        fmt::format("{}x{}", r.setting.resolution, r.setting.resolution),
        r.setting.view_count ? std::to_string(r.setting.view_count) : std::string("all"), r.grade_ms.median,
        fmt::format("{:.0f}–{:.0f}", r.grade_ms.p25, r.grade_ms.p75), r.renders,
        r.reference_full_marks ? std::string("full") : fmt::format("{:g}/{:g}", r.reference_score, r.reference_max),
        fmt::format("{}/{}", r.caught(), r.mistakes.size()), fmt::format("{}/{}", r.caught_any(), r.mistakes.size()),
        fmt::format("{}/{}", r.pairs_lost(), r.pairs()), r.mistakes_ms / 1000.0);
  }
  for (const GradingSettingResult& r : g.settings) {
    if (!r.reference_full_marks)
      out += fmt::format("  {}: the reference loses points on {}\n", setting_label(r.setting),
                         fmt::join(r.reference_lost, ", "));
    for (const MistakeOutcome& m : r.mistakes)
      if (!m.caught())
        out += fmt::format("  {}: {} keeps its points on {}\n", setting_label(r.setting), m.name, fmt::join(m.kept, ", "));
  }
  return out;
}

}  // namespace shadelab
