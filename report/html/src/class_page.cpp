// The class page: one row per submission, one column per check grouped under its lab,
// sortable, with the class's score distributions.
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "html_text.hpp"
#include "pages.hpp"

namespace shadelab::report {
using nlohmann::json;

namespace {

// Columns of the class table: every (lab, check) seen in any submission, in first-seen order.
std::vector<std::pair<std::string, std::string>> class_columns(const std::vector<SubmissionResult>& submissions) {
  std::vector<std::pair<std::string, std::string>> columns;
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& s : submissions)
    for (const auto& lab : s.grade.labs)
      for (const auto& check : lab.checks) {
        std::pair<std::string, std::string> key{lab.lab, check.name};
        if (seen.insert(key).second) columns.push_back(key);
      }
  return columns;
}

const CheckResult* find_check(const GradeResult& grade, const std::string& lab_name, const std::string& check_name) {
  for (const auto& lab : grade.labs) {
    if (lab.lab != lab_name) continue;
    for (const auto& check : lab.checks)
      if (check.name == check_name) return &check;
  }
  return nullptr;
}

// What a class cell says instead of a bare number when the points say nothing about the work.
std::string cell_verdict(const CheckResult& check, Lang lang) {
  if (check.status == Status::timeout || check.status == Status::crash) return status_text(check.status, lang);
  if (check.status == Status::skip) return tr(lang, Msg::report_not_attempted);
  if (check.status == Status::fail && !check.diagnostics.empty()) return tr(lang, Msg::report_compile_error);
  return "";
}

// Sorting on a header click; the layout probe records where the total column is drawn (the
// tests read it from headless Chromium's DOM); "#sort-COLUMN" in the URL sorts on load.
const char* class_table_script = R"JS(<script>
(function(){
  var table=document.getElementById('scores'); if(!table) return;
  function sortBy(th){
    var body=table.tBodies[0], col=+th.dataset.col, dir=th.dataset.dir==='desc'?'asc':'desc';
    table.querySelectorAll('th[data-col]').forEach(function(h){delete h.dataset.dir;});
    th.dataset.dir=dir;
    var rows=Array.prototype.slice.call(body.rows);
    rows.sort(function(x,y){
      var a=x.cells[col].dataset.v, b=y.cells[col].dataset.v, na=parseFloat(a), nb=parseFloat(b);
      var c=(isNaN(na)||isNaN(nb))?String(a).localeCompare(String(b)):na-nb;
      return dir==='asc'?c:-c;});
    rows.forEach(function(r){body.appendChild(r);});
  }
  table.querySelectorAll('th[data-col]').forEach(function(th){
    th.addEventListener('click',function(){sortBy(th);});});
  window.addEventListener('load',function(){
    var m=/^#sort-(.+)$/.exec(location.hash);
    if(m){var th=table.querySelector('th[data-key="'+m[1]+'"]'); if(th) sortBy(th);}
    var box=table.parentNode.getBoundingClientRect(), head=document.getElementById('total-head').getBoundingClientRect();
    var cell=table.tBodies[0].rows[0].cells[table.tBodies[0].rows[0].cells.length-1].getBoundingClientRect();
    document.body.dataset.layout=JSON.stringify({viewport:window.innerWidth,
      box:[box.left,box.right],head:[head.left,head.right],cell:[cell.left,cell.right],
      order:Array.prototype.map.call(table.tBodies[0].rows,function(r){return r.cells[0].dataset.v;})});
  });
})();
</script>)JS";

}  // namespace

std::vector<PlotRef> plan_class_plots(const std::vector<SubmissionResult>& submissions, PlotSet& plots, Lang lang) {
  const auto columns = class_columns(submissions);
  json totals = json::array();
  for (const auto& s : submissions)
    totals.push_back(100.0 * share(s.grade.score, s.grade.max_score));
  const std::string submissions_text = tr(lang, Msg::plot_axis_submissions);
  json total_spec = {{"title", tr(lang, Msg::report_total_distribution)},
                     {"x_label", tr(lang, Msg::plot_axis_score_share)},
                     {"y_label", submissions_text},
                     {"kind", "histogram"},
                     {"bins", 10},
                     {"log_y", false},
                     {"width", 540},
                     {"height", 340},
                     {"series", json::array({{{"name", submissions_text}, {"y", totals}}})}};
  json x = json::array(), labels = json::array(), mean_share = json::array(), passed_share = json::array();
  for (std::size_t c = 0; c < columns.size(); ++c) {
    double sum = 0;
    int graded = 0, passed = 0;
    for (const auto& s : submissions)
      if (const CheckResult* check = find_check(s.grade, columns[c].first, columns[c].second)) {
        sum += share(check->points, check->max_points);
        ++graded;
        passed += passes(check->status) ? 1 : 0;
      }
    x.push_back(int(c));
    labels.push_back(columns[c].second);
    mean_share.push_back(graded ? 100.0 * sum / graded : 0.0);
    passed_share.push_back(graded ? 100.0 * passed / graded : 0.0);
  }
  json per_check_spec = {
      {"title", tr(lang, Msg::report_score_per_check)},
      {"x_label", tr(lang, Msg::plot_axis_check)},
      {"y_label", tr(lang, Msg::plot_axis_share_of_submissions)},
      {"kind", "bar"}, {"log_y", false}, {"width", 900}, {"height", 380}, {"x_tick_labels", labels},
      {"series", json::array({{{"name", tr(lang, Msg::plot_series_mean_points)}, {"x", x}, {"y", mean_share}},
                              {{"name", tr(lang, Msg::plot_series_passed)}, {"x", x}, {"y", passed_share}}})}};
  return {{plots.add(total_spec), tr(lang, Msg::report_total_distribution)},
          {plots.add(per_check_spec), tr(lang, Msg::report_score_per_check)}};
}

std::string class_page(const std::vector<SubmissionResult>& submissions, const std::vector<std::string>& page_names,
                       const std::vector<PlotRef>& plots, const Context& context) {
  Page page;
  // Checks grouped under their lab: labs in first-seen order, checks in first-seen order.
  auto columns = class_columns(submissions);
  std::vector<std::string> lab_order;
  for (const auto& [lab, check] : columns)
    if (std::find(lab_order.begin(), lab_order.end(), lab) == lab_order.end()) lab_order.push_back(lab);
  std::stable_sort(columns.begin(), columns.end(), [&](const auto& x, const auto& y) {
    return std::find(lab_order.begin(), lab_order.end(), x.first) < std::find(lab_order.begin(), lab_order.end(), y.first);
  });
  std::map<std::string, std::string> lab_titles;
  for (const auto& s : submissions)
    for (const auto& lab : s.grade.labs) lab_titles.emplace(lab.lab, lab.title.empty() ? lab.lab : lab.title);
  double mean = 0;
  for (const auto& s : submissions) mean += share(s.grade.score, s.grade.max_score);
  mean = submissions.empty() ? 0 : mean / submissions.size();
  const Lang lang = context.lang;
  page.html = page_start(tr(lang, Msg::report_class_title), lang);
  page.html += fmt::format("<header class=\"top\"><div class=\"inner\"><div><h1>{}</h1>"
                           "<div class=\"sub\">{} submissions</div></div><div class=\"score\" id=\"score\">"
                           "<div class=\"big\">{}<small> % mean</small></div><div class=\"meter\">"
                           "<i style=\"width:{:.1f}%\"></i></div></div></div></header><main>",
                           escape_markup(tr(lang, Msg::report_class_heading)), submissions.size(),
                           format_number(100 * mean, 1), 100 * mean);
  write_notes(page, with_warnings(context));
  // Name and total stay in view (position: sticky) however many checks scroll between them.
  const std::size_t total_col = columns.size() + 1;
  page.html += fmt::format("<section id=\"class-table\"><h3>{} <span class=\"hint\">{}</span></h3>",
                           escape_markup(tr(lang, Msg::report_scores)), escape_markup(tr(lang, Msg::report_sort_hint)));
  page.html += "<div class=\"scroll\"><table class=\"summary grid\" id=\"scores\"><thead><tr>"
               "<th rowspan=\"2\" class=\"name\" data-col=\"0\" data-key=\"name\">submission</th>";
  for (const auto& lab : lab_order) {
    int span = int(std::count_if(columns.begin(), columns.end(), [&](const auto& c) { return c.first == lab; }));
    page.html += fmt::format("<th colspan=\"{}\" class=\"lab\" title=\"{}\"><span>{}</span></th>", span, escape_markup(lab),
                             escape_markup(lab_titles[lab]));
  }
  page.html += fmt::format("<th rowspan=\"2\" class=\"num total\" id=\"total-head\" data-col=\"{}\" "
                           "data-key=\"total\">total</th></tr><tr>",
                           total_col);
  std::string previous_lab;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const auto& [lab, check] = columns[c];
    page.html += fmt::format("<th class=\"check{}\" data-col=\"{}\" data-key=\"{}-{}\" title=\"{}/{}\">{}</th>",
                             lab != previous_lab ? " first" : "", c + 1, slug(lab), slug(check), escape_markup(lab),
                             escape_markup(check), escape_markup(check));
    previous_lab = lab;
  }
  page.html += "</tr></thead><tbody>";
  for (std::size_t i = 0; i < submissions.size(); ++i) {
    const auto& s = submissions[i];
    page.html += fmt::format("<tr><td class=\"name\" data-v=\"{}\"><a href=\"{}\">{}</a></td>", escape_markup(s.name),
                             escape_markup(page_names[i]), escape_markup(s.name));
    previous_lab.clear();
    for (const auto& [lab, check_name] : columns) {
      const std::string first = lab != previous_lab ? " first" : "";
      previous_lab = lab;
      const CheckResult* check = find_check(s.grade, lab, check_name);
      if (!check) {
        page.html += fmt::format("<td class=\"cell skip{}\" data-v=\"-1\" title=\"{}\">—</td>", first,
                                 escape_markup(tr(lang, Msg::report_not_graded)));
        continue;
      }
      const std::string status = to_string(check->status);
      const std::string verdict = cell_verdict(*check, lang);
      const double points = check->points;
      const std::string shown = verdict.empty()
          ? format_number(points)
          : fmt::format("<span class=\"badge {}\">{}</span>", status, escape_markup(verdict));
      page.html += fmt::format("<td class=\"cell {}{}\" data-v=\"{}\" title=\"{}\">{}</td>", status, first,
                               format_number(points, 4), escape_markup(status_text(check->status, lang) + ": " + check->message), shown);
    }
    page.html += fmt::format("<td class=\"num total\" data-v=\"{}\"><b>{}</b> / {}</td></tr>",
                             format_number(s.grade.score, 4), format_number(s.grade.score),
                             format_number(s.grade.max_score));
  }
  page.html += "</tbody></table></div></section>";
  if (!plots.empty()) {
    page.html += fmt::format("<section id=\"class-plots\"><h3>{}</h3>", escape_markup(tr(lang, Msg::report_distribution)));
    write_plots(page, plots, "plots-class");
    page.html += "</section>";
  }
  page.html += class_table_script;
  page.html += context.index_sections;
  page.html += page_end(context);
  return page.html;
}

}  // namespace shadelab::report
