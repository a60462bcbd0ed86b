// `shadelab grade`: grade a submission against the reference, print a table, write JSON.
#include <fmt/color.h>
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>

#include "shadelab/error.hpp"
#include "shadelab/grade.hpp"
#include "shadelab/text.hpp"
#include "options.hpp"
#include "verbs.hpp"

namespace shadelab::cli {

namespace fs = std::filesystem;

namespace {

struct GradeArgs {
  std::vector<std::string> labs;
  std::string submission = "student";
  std::string json_file, csv_file, junit_file, gradescope_file, image_dir, root = ".", cache_dir;
  std::uint64_t seed = 1;
  double timeout_s = 10.0;
  std::size_t memory_mb = WorkerOptions{}.memory_mb;
  std::string backend = "osmesa";
  bool showcases = false, sweeps = false;
  double budget_s = 0;
  std::vector<std::string> check_globs, exercise_globs;
  std::string hints;
  std::string lang;  // "" = each lab's [lab] lang
  bool quiet = false;
  std::optional<double> fail_under;
  bool csv_bom = false;
  bool stats = false, no_render_cache = false;
  int workers = 0;  // --workers; 0 = auto
  GradescopeVisibility gradescope_visibility = GradescopeVisibility::visible;
};

// NO_COLOR (https://no-color.org): any non-empty value turns colours off.
bool colours_allowed(int fd) {
  const char* no_color = std::getenv("NO_COLOR");
  return ::isatty(fd) && !(no_color && *no_color);
}

// Progress on stderr: on a terminal one live line rewritten in place; piped, one line per check.
class ProgressPrinter {
public:
  ProgressPrinter() : live_(::isatty(2)) {}
  ~ProgressPrinter() { clear(); }
  void operator()(const GradeProgress& p) {
    double estimate = p.done > 0 ? p.elapsed_s / double(p.done) * double(p.total - p.done) : -1;
    std::string left = estimate >= 0 ? fmt::format(", ~{:.0f} s left", estimate) : "";
    if (live_) {
      std::string line = fmt::format("[{}/{}] {} {} {} ({:.0f} s{})", p.done, p.total, printable(p.lab, false),
                                     printable(p.check, false), p.finished ? to_string(p.status) : "…",
                                     p.elapsed_s, left);
      fmt::print(stderr, "\r\033[K{}", line);
      shown_ = true;
    } else if (p.finished) {
      fmt::print(stderr, "grade: [{}/{}] {}/{} {} ({:.1f} s{})\n", p.done, p.total, printable(p.lab, false),
                 printable(p.check, false), to_string(p.status), p.elapsed_s, left);
    }
    std::fflush(stderr);
  }
  // Erases the live line, so that the table starts on a clean line.
  void clear() {
    if (live_ && shown_) fmt::print(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }

private:
  bool live_ = false, shown_ = false;
};

// Each lab's table in its language; the total in the first lab's.
// Columns are counted in characters, not bytes ("échec").
std::size_t utf8_width(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

void print_table(const GradeResult& result) {
  bool tty = colours_allowed(1);
  // Everything printed from the result goes through printable(): a student's bytes cannot
  // erase or forge lines of the table (the result holds them escaped already; this is for any other).
  auto colour = [&](Status s, Lang lang) {
    if (!tty) return status_text(s, lang);
    fmt::terminal_color c = s == Status::pass   ? fmt::terminal_color::green
                            : s == Status::warn ? fmt::terminal_color::yellow
                            : s == Status::skip ? fmt::terminal_color::white
                                                : fmt::terminal_color::red;
    return fmt::format(fmt::fg(c), "{}", status_text(s, lang));
  };
  double bonus = 0;
  const Lang total_lang = result.labs.empty() ? Lang::en : result.labs.front().lang;
  for (auto& lab : result.labs) {
    const Lang lang = lab.lang;
    fmt::print("\n{} — {}   {:.2f} / {:.2f}\n", printable(lab.lab), printable(lab.title), lab.score, lab.max_score);
    fmt::print("  {:<28} {:<8} {:>11}  {}\n", tr(lang, Msg::table_check), tr(lang, Msg::table_status),
               tr(lang, Msg::table_points), tr(lang, Msg::table_message));
    std::set<std::string> shown_diagnostics;
    for (auto& c : lab.checks) {
      if (c.bonus) bonus += c.points;
      const std::string st = status_text(c.status, lang);
      const std::size_t width = utf8_width(st);
      std::string pad(width < 8 ? 8 - width : 0, ' ');
      // A compile error repeats under every check of its exercise (and in each message, which
      // quotes the first diagnostic): its lines are shown once, under the first check.
      std::string message = printable(c.message);
      const std::string key = c.diagnostics.empty() ? "" : nlohmann::json(c.diagnostics).dump();
      bool repeated = !key.empty() && shown_diagnostics.count(key);
      bool noted = false;
      if (!c.diagnostics.empty()) {
        std::string quoted = printable(c.diagnostics[0].diagnostic.format());
        if (std::size_t at = message.find(quoted); at != std::string::npos) {
          message.replace(at, quoted.size(),
                          tr(lang, repeated ? Msg::compile_error_same : Msg::compile_error_below));
          noted = repeated;
        }
      }
      fmt::print("  {:<28} {}{} {:>5.2f}/{:<5.2f}{} {}\n", printable(c.name), colour(c.status, lang), pad, c.points,
                 c.max_points, c.bonus ? "+" : " ", message);
      if (repeated && !noted) fmt::print("      {}\n", tr(lang, Msg::compile_error_same_line));
      if (!c.diagnostics.empty() && !repeated) {
        shown_diagnostics.insert(key);
        for (auto& d : c.diagnostics) fmt::print("      {}\n", printable(d.display_text()));
      }
    }
  }
  fmt::print("\n{}", tr(total_lang, Msg::table_score, result.score, result.max_score));
  if (bonus > 0) fmt::print("{}", tr(total_lang, Msg::table_bonus, bonus));
  fmt::print("\n");
}

// What the grade did and what it skipped, per lab (the same counters as the JSON's stats).
void print_stats(const nlohmann::json& result) {
  for (const auto& lab : result.value("labs", nlohmann::json::array())) {
    const auto& s = lab.value("stats", nlohmann::json::object());
    fmt::print("stats {}: {} renders ({:.0f} ms), {} submission renders cached, {} reference renders cached, "
               "{} checks not attempted, {:.0f} ms\n",
               lab.value("lab", ""), s.value("renders", 0), s.value("render_wall_ms", 0.0),
               s.value("submission_cache_hits", 0), s.value("reference_cache_hits", 0), s.value("not_attempted", 0),
               s.value("wall_ms", 0.0));
  }
  const auto& g = result.value("stats", nlohmann::json::object());
  fmt::print("stats: {:.0f} ms in all; worker starts: reference {}, submission {} + {} rendering ahead\n",
             g.value("wall_ms", 0.0), g.value("reference_worker_starts", 0), g.value("submission_worker_starts", 0),
             g.value("second_submission_worker_starts", 0));
}

}  // namespace

void add_grade_verb(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<GradeArgs>();
  CLI::App* cmd = app.add_subcommand("grade", "grade a submission against the reference shaders");
  cmd->add_option("--lab", args->labs, "lab to grade (repeatable; default: every lab)")->check(lab_name_validator());
  cmd->add_option("--submission", args->submission, "folder holding one folder per lab (default: student)");
  cmd->add_option("--json", args->json_file, fmt::format("write the verdicts as JSON (schema {}) to FILE", kGradeSchema));
  cmd->add_option("--csv", args->csv_file, "also write one CSV row per check to FILE");
  cmd->add_option("--junit", args->junit_file, "also write JUnit XML (one testcase per check) to FILE");
  cmd->add_option("--gradescope", args->gradescope_file, "also write Gradescope's results.json to FILE");
  cmd->add_flag("--csv-bom", args->csv_bom, "start the CSV with a UTF-8 byte order mark (Excel then shows accents)");
  const std::map<std::string, GradescopeVisibility> visibilities = {
      {"hidden", GradescopeVisibility::hidden}, {"after_due_date", GradescopeVisibility::after_due_date},
      {"after_published", GradescopeVisibility::after_published}, {"visible", GradescopeVisibility::visible}};
  cmd->add_option("--gradescope-visibility", args->gradescope_visibility,
                  "who sees the Gradescope tests: hidden, after_due_date, after_published, visible (default)")
      ->transform(CLI::CheckedTransformer(visibilities));
  cmd->add_option("--images", args->image_dir, "write submission/reference/heat-map PNGs under DIR");
  cmd->add_flag("--showcases", args->showcases, "also render each lab's technique progressions (needs --images)");
  cmd->add_flag("--sweeps", args->sweeps, "also run each lab's sweeps (data of the report's plots)");
  cmd->add_option("--seed", args->seed, "seed of the random views (default 1)")->check(unsigned_validator());
  cmd->add_option("--root", args->root, "repository root holding labs/ and reference/ (default .)");
  cmd->add_option("--cache", args->cache_dir, "cache folder (default ROOT/.shadelab-cache)");
  cmd->add_option("--timeout", args->timeout_s, "wall-clock limit per render in seconds (default 10)")
      ->check(seconds_validator());
  cmd->add_option("--memory-mb", args->memory_mb,
                  fmt::format("memory limit of the render process (default 4096, at least {} here)",
                              worker_memory_floor_mb()))
      ->check(memory_validator());
  add_backend_option(cmd, args->backend);
  add_lang_option(cmd, args->lang);
  cmd->add_option("--check", args->check_globs, "grade only the checks whose name matches GLOB (fnmatch; repeatable)");
  cmd->add_option("--exercise", args->exercise_globs,
                  "grade only the checks of the exercises matching GLOB (fnmatch; repeatable; 'all' = whole-program checks)");
  cmd->add_option("--budget", args->budget_s,
                  "time budget of the submission in seconds: past it, the checks left are `timeout` (default: none)")
      ->check(seconds_validator());
  cmd->add_flag("-q,--quiet", args->quiet, "no progress on stderr");
  cmd->add_flag("--stats", args->stats,
                "after the table, per lab: renders made, renders served from the caches, checks not attempted, time");
  cmd->add_option("--workers", args->workers,
                  "submission render workers: 2 renders a lab's checks ahead on a second core, 1 one after the "
                  "other; 0 (default) = 2 while the load average is under the core count, else 1")
      ->check(CLI::Range(0, 2));
  cmd->add_flag("--no-render-cache", args->no_render_cache,
                "render every submission view again (default: reuse renders made from the same files and job)");
  cmd->add_option("--hints", args->hints,
                  "what a failing check discloses, for every lab: none, diagnosis (the known mistake it looks "
                  "like) or full (also the formula hint); default: each lab's [lab] hints")
      ->check(CLI::IsMember({"none", "diagnosis", "full"}));
  cmd->add_option("--fail-under", args->fail_under, "exit 1 when the total score is below SCORE (CI gating)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              std::size_t used = 0;
              double v = std::stod(text, &used);
              if (used == text.size() && std::isfinite(v)) return {};
            } catch (const std::exception&) {
            }
            return fmt::format("'{}' must be a score (a number, e.g. 8.5)", printable(text));
          },
          "SCORE"));
  cmd->callback([args, &exit_code] {
    // Before any grading: a bad output path must not cost a whole run, nor overwrite an input.
    fs::path root = args->root;
    check_outputs({{"--json", args->json_file}, {"--csv", args->csv_file}, {"--junit", args->junit_file},
                   {"--gradescope", args->gradescope_file}, {"--images", args->image_dir, true}},
                  {args->submission, root / "labs", root / "reference"});
    GradeOptions o;
    o.labs = args->labs;
    o.submission = args->submission;
    o.root = args->root;
    o.seed = args->seed;
    o.image_dir = args->image_dir;
    o.cache_dir = args->cache_dir;
    o.render_timeout_s = args->timeout_s;
    o.worker_memory_mb = args->memory_mb;
    o.backend = args->backend;
    o.showcases = args->showcases;
    o.sweeps = args->sweeps;
    o.budget_s = args->budget_s;
    o.check_globs = args->check_globs;
    o.exercise_globs = args->exercise_globs;
    o.render_cache = !args->no_render_cache;
    o.submission_workers = args->workers;
    o.hints = args->hints;
    if (!args->lang.empty()) o.lang = parse_lang(args->lang);
    auto progress = std::make_shared<ProgressPrinter>();
    if (!args->quiet) o.progress = [progress](const GradeProgress& p) { (*progress)(p); };
    GradeResult result;
    try {
      result = grade_submission(o);
    } catch (...) {
      progress->clear();  // the error message starts on a line of its own
      throw;
    }
    progress->clear();
    if (!args->json_file.empty()) write_json_atomically(args->json_file, result);
    if (!args->csv_file.empty()) write_text_atomically(args->csv_file, grade_to_csv(result, args->csv_bom));
    if (!args->junit_file.empty()) write_text_atomically(args->junit_file, grade_to_junit(result));
    if (!args->gradescope_file.empty()) write_json_atomically(args->gradescope_file, grade_to_gradescope(result, args->gradescope_visibility));
    print_table(result);
    if (args->stats) print_stats(result);
    exit_code = 0;
    if (args->fail_under && result.score < *args->fail_under) {
      fmt::print(stderr, "grade: score {:.2f} is below --fail-under {:g}\n", result.score, *args->fail_under);
      exit_code = int(ExitCode::failure);
    }
  });
}

}  // namespace shadelab::cli
