// The report: grade results read (the typed result, through its JSON edge), plots planned and
// drawn in one shadelab-plot run, then the pages (pages.hpp) written atomically.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <set>

#include <unistd.h>

#include "bench_section.hpp"
#include "stress_section.hpp"
#include "html_text.hpp"
#include "mutation_section.hpp"
#include "pages.hpp"
#include "process.hpp"
#include "shadelab/error.hpp"

namespace shadelab::report {
namespace fs = std::filesystem;
using nlohmann::json;

fs::path find_plot_executable() {
  if (const char* env = std::getenv("SHADELAB_PLOT"); env && *env) return access(env, X_OK) == 0 ? fs::path(env) : fs::path();
#ifdef SHADELAB_PLOT_BUILD_PATH
  if (access(SHADELAB_PLOT_BUILD_PATH, X_OK) == 0) return SHADELAB_PLOT_BUILD_PATH;
#endif
  std::error_code error;
  fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    for (const fs::path& candidate : {self.parent_path() / "shadelab-plot",
                                      self.parent_path().parent_path() / "report/plot/shadelab-plot"})
      if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return find_in_path("shadelab-plot");
}

SubmissionResult load_grade_json(const fs::path& grade_json, std::string name) {
  std::ifstream in(grade_json);
  if (!in) throw InputError("cannot read the grade result; give a grade.json written by `shadelab grade`", grade_json);
  SubmissionResult result;
  try {
    result.grade = json::parse(in).get<GradeResult>();
  } catch (const json::parse_error& e) {
    throw InputError(std::string("not valid JSON: ") + e.what(), grade_json);
  } catch (const InputError& e) {
    throw InputError(e.what(), grade_json);  // what is wrong, located in this file
  }
  fs::path folder = grade_json.parent_path();
  result.image_dir = folder;
  if (!result.grade.image_dir.empty()) result.image_dir = folder / result.grade.image_dir;
  if (name.empty()) name = result.grade.submission;
  if (name.empty()) name = folder.filename().string();
  result.name = fs::path(name).filename().string();
  if (result.name.empty()) result.name = name;
  return result;
}

ReportSummary write_report(const std::vector<SubmissionResult>& submissions, const ReportOptions& options) {
  if (submissions.empty()) throw InputError("nothing to report: give at least one submission");
  std::ostream& log = options.log ? *options.log : std::cerr;
  const fs::path out_dir = options.out_dir;
  std::error_code error;
  fs::create_directories(out_dir / "data" / "plots", error);
  if (error) throw InputError("cannot create the report folder: " + error.message(), out_dir);

  // Page names: unique slugs even when two submission folders share a name.
  std::vector<std::string> page_names;
  std::set<std::string> used;
  for (const auto& s : submissions) {
    std::string base = slug(s.name), candidate = base;
    for (int n = 2; !used.insert(candidate).second; ++n) candidate = base + "-" + std::to_string(n);
    page_names.push_back("submissions/" + candidate + ".html");
  }

  Context context;
  context.generated_at = now_text();
  context.warnings = options.warnings;
  context.lang = options.lang;
  PlotSet plots(out_dir / "data" / "plots");
  std::vector<SubmissionPlots> submission_plots;
  std::vector<PlotRef> class_plots;
  std::vector<nlohmann::json> benches;
  for (const auto& [path, doc] : options.benches) benches.push_back(doc);
  std::vector<std::vector<PlotRef>> bench_plots(benches.size());
  std::vector<std::vector<PlotRef>> stress_plots(options.stresses.size());
  if (options.plots) {
    for (const auto& s : submissions) submission_plots.push_back(plan_submission_plots(s, plots, context.lang));
    if (submissions.size() > 1) class_plots = plan_class_plots(submissions, plots, context.lang);
    bench_plots = plan_bench_plots(benches, plots);
    stress_plots = plan_stress_plots(options.stresses, plots);
    fs::path executable = options.plot_executable.empty() ? find_plot_executable() : options.plot_executable;
    plots.draw(executable, options.plot_timeout_s, log, context.notes);
  } else {
    submission_plots.resize(submissions.size());
  }

  ReportSummary summary;
  summary.index = out_dir / "index.html";
  summary.notes = context.notes;
  summary.plots_requested = plots.requested();
  summary.plots_made = plots.made();
  // Mutation results: scores on the index, the mutants (they quote the reference) on their own page.
  // Bench results (run time against error), then mutation results: the index page's last sections.
  std::string index_sections =
      bench_sections_html(benches, bench_plots) + stress_sections_html(options.stresses, stress_plots);
  if (!options.mutations.empty()) {
    const fs::path page = out_dir / "mutation.html";
    write_text_atomically(page, mutation_page(options.mutations, context));
    summary.pages.push_back(page);
    index_sections += mutation_summary_html(options.mutations, "mutation.html");
  }
  if (submissions.size() == 1) {
    context.index_sections = index_sections;
    write_text_atomically(summary.index, submission_page(submissions[0], submission_plots[0], context, ""));
    summary.pages.push_back(summary.index);
    return summary;
  }
  fs::create_directories(out_dir / "submissions");
  for (std::size_t i = 0; i < submissions.size(); ++i) {
    fs::path page = out_dir / page_names[i];
    write_text_atomically(page, submission_page(submissions[i], submission_plots[i], context,
                                                " · <a href=\"../index.html\">class page</a>"));
    summary.pages.push_back(page);
  }
  context.index_sections = index_sections;
  write_text_atomically(summary.index, class_page(submissions, page_names, class_plots, context));
  summary.pages.push_back(summary.index);
  return summary;
}

}  // namespace shadelab::report
