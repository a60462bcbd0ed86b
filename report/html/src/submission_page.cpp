// A submission's page: score, a summary table, then per lab its showcases, plots and one card
// per check (message, diagnostics, illustrated views, a row per view).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "html_text.hpp"
#include "pages.hpp"
#include "shadelab/metric_registry.hpp"

namespace shadelab::report {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path image_path(const SubmissionResult& submission, const std::string& relative) {
  if (relative.empty()) return {};
  fs::path p = relative;
  return p.is_absolute() ? p : submission.image_dir / p;
}

// The lines around a diagnostic, as the grader recorded them. Never read from disk: the grader
// records lines of the student's own and the lab's files only, so no instructor file (reference
// answer) can reach a page, whatever path a diagnostic names.
std::string excerpt_html(const Diagnostic& d) {
  std::string out;
  if (d.instructor_code) return out;
  if (d.excerpt_first > 0 && !d.excerpt.empty()) {
    int n = d.excerpt_first;
    for (const auto& l : d.excerpt) {
      std::string text = fmt::format("<span class=\"ln\">{:>4} |</span> {}", n, escape_markup(l));
      out += n == d.line ? "<span class=\"hit\">" + text + "</span>\n" : text + "\n";
      ++n;
    }
    return out;
  }
  if (!d.source_line.empty())
    out += fmt::format("<span class=\"hit\"><span class=\"ln\">{:>4} |</span> {}</span>\n",
                       d.line > 0 ? std::to_string(d.line) : std::string("?"), escape_markup(d.source_line));
  return out;
}

void write_diagnostics(Page& page, const std::vector<CheckDiagnostic>& diagnostics) {
  for (const auto& cd : diagnostics) {
    const Diagnostic& d = cd.diagnostic;
    page.html += "<pre class=\"diag\">";
    std::string location = d.file.empty() ? std::string() : d.file + (d.line > 0 ? ":" + std::to_string(d.line) : "");
    page.html += fmt::format("<span class=\"loc\">{}</span>{}<span class=\"err\">{}</span>: {}\n",
                             escape_markup(location), location.empty() ? "" : ": ",
                             escape_markup(d.severity.empty() ? "error" : d.severity), escape_markup(d.message));
    page.html += excerpt_html(d);
    page.html += "</pre>";
  }
}

// A metric as a page shows it: +inf (PSNR of equal images) as ∞, decibels with 2 decimals, others 4.
std::string metric_text(const std::string& name, double value) {
  if (std::isinf(value) && value > 0) return "∞";
  const MetricSpec* m = find_metric(name);
  return format_number(value, m && m->kind == MetricKind::decibel ? 2 : 4);
}

// The registry's metrics first, in its order; any others (a newer grader's) after, by name.
void write_metrics(Page& page, const std::map<std::string, double>& metrics) {
  if (metrics.empty()) return;
  page.html += "<table class=\"metrics\">";
  auto row = [&](const std::string& key, std::string_view label) {
    page.html += fmt::format("<tr><td>{}</td><td>{}</td></tr>", escape_markup(label),
                             escape_markup(metric_text(key, metrics.at(key))));
  };
  for (const MetricSpec& m : metric_registry())
    if (metrics.count(std::string(m.name))) row(std::string(m.name), m.table_label);
  for (const auto& [key, value] : metrics)
    if (!find_metric(key) || find_metric(key)->name != key) row(key, key);
  page.html += "</table>";
}

void write_view(Page& page, const SubmissionResult& submission, const ViewResult& view, Lang lang) {
  page.html += "<div class=\"view\"><div class=\"triptych dark\">";
  const ViewImages images = view.images.value_or(ViewImages{});
  const std::pair<const std::string*, std::string> panels[] = {{&images.submission, tr(lang, Msg::report_submission)},
                                                              {&images.reference, tr(lang, Msg::report_reference)},
                                                              {&images.heatmap, tr(lang, Msg::report_flip_error)}};
  const char* roles[] = {"submission", "reference", "heatmap"};
  for (int i = 0; i < 3; ++i) {
    const auto& [path, label] = panels[i];
    page.html += "<figure>";
    page.image(image_path(submission, *path), fmt::format("{} — {}", view.name, label), 256, roles[i]);
    page.html += fmt::format("<figcaption>{}</figcaption></figure>", label);
  }
  page.html += "</div><div>";
  page.html += fmt::format("<h4>{} {}</h4>", badge(view.status, lang), escape_markup(view.name));
  if (view.images)
    page.html += fmt::format("<button type=\"button\" class=\"compare-button\">{}</button>",
                             escape_markup(tr(lang, Msg::report_compare)));
  if (!view.message.empty()) page.html += fmt::format("<div class=\"vmsg\">{}</div>", escape_markup(view.message));
  write_metrics(page, view.metrics);
  page.html += "</div></div>";
}

// One row per view: its status and the metrics a student compares first (the registry's columns).
void write_view_table(Page& page, const std::vector<ViewResult>& views, Lang lang) {
  if (views.size() < 2) return;
  page.html += fmt::format("<table class=\"metrics views\"><tr><th>{}</th><th>{}</th>",
                           escape_markup(tr(lang, Msg::report_view)), escape_markup(tr(lang, Msg::table_status)));
  for (const MetricSpec& m : metric_registry())
    if (!m.column.empty()) page.html += fmt::format("<th>{}</th>", escape_markup(m.column));
  page.html += "</tr>";
  for (const auto& view : views) {
    page.html += fmt::format("<tr><td>{}</td><td>{}</td>", escape_markup(view.name), badge(view.status, lang));
    for (const MetricSpec& m : metric_registry()) {
      if (m.column.empty()) continue;
      auto it = view.metrics.find(std::string(m.name));
      page.html += fmt::format("<td>{}</td>", escape_markup(it == view.metrics.end() ? "–" : metric_text(it->first, it->second)));
    }
    page.html += "</tr>";
  }
  page.html += "</table>";
}

std::string lab_id(const LabResult& lab) { return "lab-" + slug(lab.lab); }
std::string check_id(const LabResult& lab, const CheckResult& check) {
  return "check-" + slug(lab.lab) + "-" + slug(check.name);
}

// Two failing views show what is wrong and whether it depends on the view; a third made a
// template's page (every check failing) weigh over 2 MB.
constexpr std::size_t kIllustratedViews = 2;

void write_check(Page& page, const SubmissionResult& submission, const LabResult& lab, const CheckResult& check,
                 Lang lang) {
  page.html += fmt::format("<article class=\"card check {}\" id=\"{}\"><div class=\"check-head\">{}"
                           "<span class=\"name\">{}</span><span class=\"exercise\">{}</span>{}"
                           "<span class=\"pts\">{} / {}</span></div>",
                           status_class(check.status), check_id(lab, check), badge(check.status, lang),
                           escape_markup(check.name), escape_markup(check.exercise),
                           check.bonus ? "<span class=\"tag\">bonus</span>" : "", format_number(check.points),
                           format_number(check.max_points));
  if (!check.message.empty()) page.html += fmt::format("<p class=\"message\">{}</p>", escape_markup(check.message));
  write_diagnostics(page, check.diagnostics);
  const auto& views = check.views;
  if (!views.empty()) {
    // Passing checks fold their views away (a native <details>, no script needed).
    page.html += fmt::format("<details{}><summary>{} view{}</summary>", check.status == Status::pass ? "" : " open",
                             views.size(), views.size() == 1 ? "" : "s");
    // Pictures for at most kIllustratedViews views (the failing ones first, else the first view) and one
    // table row for every view: a check has up to a dozen views, and embedding every triptych
    // made a page of ~10 MB.
    std::vector<const ViewResult*> illustrated;
    for (const auto& view : views)
      if (view.status != Status::pass && illustrated.size() < kIllustratedViews) illustrated.push_back(&view);
    if (illustrated.empty()) illustrated.push_back(&views[0]);
    for (const ViewResult* view : illustrated) write_view(page, submission, *view, lang);
    write_view_table(page, views, lang);
    page.html += "</details>";
  }
  page.html += "</article>";
}

// Sweeps are plot-ready; a log axis when the errors span more than two decades.
json sweep_spec(const SweepResult& sweep) {
  json spec = {{"title", sweep.title.empty() ? sweep.name : sweep.title},
               {"x_label", sweep.x_label},
               {"y_label", sweep.y_label},
               {"kind", "line"},
               {"width", 540},
               {"height", 340},
               {"series", json::array()}};
  double lo = INFINITY, hi = 0;
  for (const auto& s : sweep.series) {
    spec["series"].push_back({{"name", s.name}, {"x", s.x}, {"y", s.y}});
    for (double y : s.y)
      if (y > 0) lo = std::min(lo, y), hi = std::max(hi, y);
  }
  spec["log_y"] = std::isfinite(lo) && hi / lo > 100.0;
  return spec;
}

json points_spec(const LabResult& lab, Lang lang) {
  json earned = json::array(), max_points = json::array(), x = json::array(), labels = json::array();
  int i = 0;
  for (const auto& check : lab.checks) {
    x.push_back(i++);
    earned.push_back(check.points);
    max_points.push_back(check.max_points);
    labels.push_back(check.name);
  }
  return {{"title", tr(lang, Msg::report_points_per_check, lab.title.empty() ? lab.lab : lab.title)},
          {"x_label", tr(lang, Msg::plot_axis_check)},
          {"y_label", tr(lang, Msg::plot_axis_points)},
          {"kind", "bar"},
          {"log_y", false},
          {"width", 540},
          {"height", 340},
          {"x_tick_labels", labels},
          {"series", json::array({{{"name", tr(lang, Msg::plot_series_earned)}, {"x", x}, {"y", earned}},
                                  {{"name", "max"}, {"x", x}, {"y", max_points}}})}};
}

// The submission folder as a reader needs it: relative to where the report was made when below
// it, else its last two parts. A page is mailed and projected: no home or build folders in it.
std::string shown_path(const std::string& recorded) {
  fs::path path(recorded);
  if (!path.is_absolute()) return recorded;
  std::error_code error;
  fs::path relative = path.lexically_relative(fs::current_path(error));
  if (!error && !relative.empty() && *relative.begin() != "..") return relative.string();
  return (fs::path("…") / path.parent_path().filename() / path.filename()).string();
}

void write_showcases(Page& page, const SubmissionResult& submission, const LabResult& lab, Lang lang) {
  if (lab.showcases.empty()) return;
  page.html += fmt::format("<section class=\"showcases\" id=\"showcases-{}\"><h3>{}</h3>", slug(lab.lab),
                           escape_markup(tr(lang, Msg::report_showcase)));
  for (const auto& showcase : lab.showcases) {
    page.html += fmt::format("<div class=\"card\" id=\"showcase-{}-{}\"><div class=\"check-head\">"
                             "<span class=\"name\">{}</span></div><div class=\"progression dark\">",
                             slug(lab.lab), slug(showcase.name),
                             escape_markup(showcase.title.empty() ? showcase.name : showcase.title));
    // Every step on one row when it fits the page (1060 px less the arrows), else wrap.
    const int count = std::max<int>(1, int(showcase.steps.size()));
    const int step_width = std::clamp((1060 - 36 * (count - 1)) / count, 120, 176);
    bool first = true;
    for (const auto& step : showcase.steps) {
      if (!first) page.html += "<span class=\"arrow\">→</span>";
      first = false;
      page.html += fmt::format("<figure style=\"width:{}px\">", step_width);  // long labels wrap
      page.image(image_path(submission, step.image), step.label, step_width);
      page.html += fmt::format("<figcaption>{}</figcaption></figure>", escape_markup(step.label));
    }
    page.html += "</div></div>";
  }
  page.html += "</section>";
}

}  // namespace

SubmissionPlots plan_submission_plots(const SubmissionResult& submission, PlotSet& plots, Lang lang) {
  SubmissionPlots planned;
  for (const auto& lab : submission.grade.labs) {
    auto& refs = planned.per_lab[lab.lab];
    for (const auto& sweep : lab.sweeps)
      refs.push_back({plots.add(sweep_spec(sweep)), sweep.title.empty() ? sweep.name : sweep.title});
    if (!lab.checks.empty())
      refs.push_back({plots.add(points_spec(lab, lang)), tr(lang, Msg::report_points_caption)});
  }
  return planned;
}

std::string submission_page(const SubmissionResult& submission, const SubmissionPlots& plots, const Context& context,
                            const std::string& back_link) {
  const GradeResult& grade = submission.grade;
  Page page;
  const Lang lang = context.lang;
  page.html = page_start(tr(lang, Msg::report_submission_title, submission.name), lang);
  page.html += "<header class=\"top\"><div class=\"inner\"><div>";
  page.html += fmt::format("<h1>{}</h1>", escape_markup(tr(lang, Msg::report_submission_heading, submission.name)));
  page.html += fmt::format("<div class=\"sub\">{}{}</div>",
                           escape_markup(tr(lang, Msg::report_submission_line,
                                            shown_path(grade.submission.empty() ? submission.name : grade.submission),
                                            grade.seed)),
                           back_link);
  // How the result was made (grade JSON's `run`): a result is only comparable on the same renderer.
  const RunInfo& run = grade.run;
  // The grade's ISO date ("2026-12-25T12:59:10Z") as a reader writes it: "2026-12-25 12:59 UTC".
  std::string date = run.date;
  if (date.size() == 20 && date[10] == 'T' && date.back() == 'Z') date = date.substr(0, 10) + " " + date.substr(11, 5) + " UTC";
  if (!run.shadelab_version.empty() || !run.date.empty())
    page.html += fmt::format("<div class=\"sub\" id=\"run\">{}</div>",
                             escape_markup(tr(lang, Msg::report_run_line, run.shadelab_version, run.gl_renderer,
                                              run.gl_version, date)));
  page.html += "<div class=\"chips\">";
  std::map<Status, int> counts;
  for (const auto& lab : grade.labs)
    for (const auto& check : lab.checks) ++counts[check.status];
  for (auto& [status, n] : counts) page.html += fmt::format("{} <span class=\"sub\">×{}</span> ", badge(status, lang), n);
  page.html += "</div></div>";
  page.html += fmt::format("<div class=\"score\" id=\"score\"><div class=\"big\">{} <small>/ {}</small></div>"
                           "<div class=\"meter\"><i style=\"width:{:.1f}%\"></i></div></div></div></header><main>",
                           format_number(grade.score), format_number(grade.max_score),
                           100.0 * std::clamp(share(grade.score, grade.max_score), 0.0, 1.0));
  write_notes(page, back_link.empty() ? with_warnings(context) : context.notes);

  // At a glance: every check of every lab in one table, linking to its card.
  page.html += fmt::format("<section id=\"summary\"><table class=\"summary\"><tr><th>{}</th><th>{}</th>"
                           "<th>{}</th><th>{}</th><th class=\"num\">{}</th></tr>",
                           escape_markup(tr(lang, Msg::report_lab)), escape_markup(tr(lang, Msg::table_check)),
                           escape_markup(tr(lang, Msg::table_status)), escape_markup(tr(lang, Msg::table_message)),
                           escape_markup(tr(lang, Msg::table_points)));
  for (const auto& lab : grade.labs)
    for (const auto& check : lab.checks) {
      std::string message = check.message;
      if (message.size() > 110) message = message.substr(0, 107) + "…";
      page.html += fmt::format("<tr><td>{}</td><td><a href=\"#{}\">{}</a></td><td>{}</td><td>{}</td>"
                               "<td class=\"num\">{} / {}</td></tr>",
                               escape_markup(lab.lab), check_id(lab, check), escape_markup(check.name),
                               badge(check.status, lang), escape_markup(message), format_number(check.points),
                               format_number(check.max_points));
    }
  page.html += "</table></section>";

  for (const auto& lab : grade.labs) {
    page.html += fmt::format("<section class=\"lab\" id=\"{}\"><h2>{} <span class=\"exercise\">{}</span>"
                             "<span class=\"pts\">{} / {}</span></h2>",
                             lab_id(lab), escape_markup(lab.title.empty() ? lab.lab : lab.title),
                             escape_markup(lab.lab), format_number(lab.score), format_number(lab.max_score));
    write_showcases(page, submission, lab, lang);
    auto lab_plots = plots.per_lab.find(lab.lab);
    if (lab_plots != plots.per_lab.end() && !lab_plots->second.empty()) {
      page.html += fmt::format("<h3>{}</h3>", escape_markup(tr(lang, Msg::report_plots)));
      write_plots(page, lab_plots->second, "plots-" + slug(lab.lab));
    }
    page.html += fmt::format("<section class=\"checks\" id=\"checks-{}\"><h3>{}</h3>", slug(lab.lab),
                             escape_markup(tr(lang, Msg::report_checks)));
    for (const auto& check : lab.checks) write_check(page, submission, lab, check, lang);
    page.html += "</section></section>";
  }
  page.html += context.index_sections;
  page.html += page_end(context);
  return page.html;
}

}  // namespace shadelab::report
