// Mutation results: read (load_mutate_json) and as HTML; every string from the JSON goes
// through escape_markup.
#include "mutation_section.hpp"

#include <fmt/format.h>

#include <fstream>

#include "html_text.hpp"
#include "pages.hpp"
#include "shadelab/error.hpp"
#include "shadelab/mutate.hpp"
#include "shadelab/text.hpp"
#include "shadelab/util.hpp"

namespace shadelab::report {
namespace {
using nlohmann::json;

// Tolerant access: the mutate result is read as JSON (it has no typed form), and an optional key
// may be missing.
std::string json_string(const json& object, const char* key, const std::string& fallback = {}) {
  if (!object.is_object()) return fallback;
  auto it = object.find(key);
  if (it == object.end() || it->is_null()) return fallback;
  if (it->is_string()) return it->get<std::string>();
  return it->dump();
}

std::string score_text(const json& score) {
  return score.is_number() ? format_number(100.0 * score.get<double>(), 1) + " %" : "n/a";
}

std::size_t count(const json& run, const char* key) {
  const json counts = run.value("counts", json::object());
  return counts.is_object() && counts.contains(key) && counts[key].is_number_unsigned() ? counts[key].get<std::size_t>()
                                                                                        : 0;
}

std::string lab_anchor(const json& run) { return "mutation-" + slug(json_string(run, "lab", "lab")); }

// file:line: - old / + new, and what each check said.
std::string mutant_html(const json& exercise, const json& m) {
  const std::string where =
      fmt::format("{}:{}:", json_string(exercise, "file"), m.value("line", 0));
  std::string verdicts;
  if (m.contains("checks") && m["checks"].is_object())
    for (const auto& [check, verdict] : m["checks"].items())
      verdicts += fmt::format("{}{} {}", verdicts.empty() ? "" : ", ", check,
                              verdict.is_string() ? verdict.get<std::string>() : "?");
  std::string html = fmt::format("<pre class=\"diff\">{} <del>- {}</del>\n{} <ins>+ {}</ins></pre>",
                                 escape_markup(where), escape_markup(json_string(m, "before")), escape_markup(where),
                                 escape_markup(json_string(m, "after")));
  html += fmt::format("<div class=\"sub\">{} #{}{}{}</div>", escape_markup(json_string(m, "op")),
                      m.value("index", 0), verdicts.empty() ? "" : " · " + escape_markup(verdicts),
                      m.contains("message") ? " · " + escape_markup(json_string(m, "message")) : "");
  return html;
}

std::string mutants_html(const json& run, const std::string& status) {
  std::string html;
  for (const auto& e : run.value("exercises", json::array()))
    for (const auto& m : e.value("mutants", json::array()))
      if (json_string(m, "status") == status) html += mutant_html(e, m);
  return html;
}

}  // namespace

std::string mutation_summary_html(const std::vector<json>& runs, const std::string& page) {
  if (runs.empty()) return {};
  std::string html =
      "<section id=\"mutation\"><h3>Mutation testing of the checks <span class=\"hint\">(shadelab mutate: "
      "plausible mistakes made in the reference, and how many the checks catch)</span></h3>"
      "<table class=\"summary\"><tr><th>lab</th><th class=\"num\">mutation score</th><th class=\"num\">killed</th>"
      "<th class=\"num\">survived</th><th class=\"num\">equivalent</th><th class=\"num\">stillborn</th></tr>";
  for (const auto& run : runs)
    html += fmt::format("<tr><td><a href=\"{}#{}\">{}</a></td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
                        "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td></tr>",
                        escape_markup(page), escape_markup(lab_anchor(run)), escape_markup(json_string(run, "lab")),
                        score_text(run.value("score", json())), count(run, "killed"), count(run, "survived"),
                        count(run, "equivalent"), count(run, "stillborn"));
  return html + "</table></section>";
}

std::string mutation_sections_html(const std::vector<json>& runs) {
  std::string html;
  for (const auto& run : runs) {
    const json info = run.value("run", json::object());
    html += fmt::format("<section class=\"lab\" id=\"{}\"><h2>{} <span class=\"exercise\">{}</span>"
                        "<span class=\"pts\">mutation score {}</span></h2>",
                        escape_markup(lab_anchor(run)), escape_markup(json_string(run, "lab")),
                        escape_markup(json_string(run, "title")), score_text(run.value("score", json())));
    const int cap = info.value("max_mutants", 0);
    html += fmt::format("<p class=\"sub\">{} killed, {} survived, {} equivalent, {} stillborn · {} mutants graded of {} "
                        "generated ({}) · {} · {} · {}</p>",
                        count(run, "killed"), count(run, "survived"), count(run, "equivalent"), count(run, "stillborn"),
                        count(run, "mutants"), run.value("generated", 0),
                        cap > 0 ? fmt::format("at most {} per file", cap) : std::string("all of them"),
                        escape_markup(json_string(info, "gl_renderer", "?")),
                        escape_markup(json_string(info, "gl_version", "?")), escape_markup(json_string(info, "date", "?")));
    html += "<table class=\"summary\"><tr><th>exercise (file) / check</th><th class=\"num\">killed</th>"
            "<th class=\"num\">missed</th><th class=\"num\">score</th><th>mutants</th></tr>";
    for (const auto& e : run.value("exercises", json::array())) {
      const json c = e.value("counts", json::object());
      const std::size_t killed = c.value("killed", std::size_t(0)), survived = c.value("survived", std::size_t(0));
      html += fmt::format("<tr><td><b>{}</b> ({})</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
                          "<td class=\"num\">{}</td><td>{} graded of {}: {} equivalent, {} stillborn</td></tr>",
                          escape_markup(json_string(e, "exercise")), escape_markup(json_string(e, "file")), killed,
                          survived, score_text(e.value("score", json())), e.value("graded", 0), e.value("generated", 0),
                          c.value("equivalent", 0), c.value("stillborn", 0));
      for (const auto& k : e.value("checks", json::array()))
        html += fmt::format("<tr><td>&nbsp;&nbsp;{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
                            "<td class=\"num\">{}</td><td></td></tr>",
                            escape_markup(json_string(k, "name")), k.value("killed", 0), k.value("missed", 0),
                            score_text(k.value("score", json())));
      std::string not_calling;
      for (const auto& k : e.value("checks_not_calling", json::array()))
        if (k.is_string()) not_calling += (not_calling.empty() ? "" : ", ") + k.get<std::string>();
      if (!not_calling.empty())
        html += fmt::format("<tr><td colspan=\"5\" class=\"sub\">&nbsp;&nbsp;not graded on {}: its program does not "
                            "call this file</td></tr>",
                            escape_markup(not_calling));
    }
    html += "</table>";
    const std::string survived = mutants_html(run, "survived"), equivalent = mutants_html(run, "equivalent"),
                      stillborn = mutants_html(run, "stillborn");
    html += fmt::format("<h3>Surviving mutants ({})</h3>", count(run, "survived"));
    html += survived.empty() ? "<p>None: every mutant that changes the output fails a check.</p>" : survived;
    if (!equivalent.empty())
      html += fmt::format("<details><summary>Equivalent or untestable here ({}): output identical to the reference's "
                          "on every check</summary>{}</details>",
                          count(run, "equivalent"), equivalent);
    if (!stillborn.empty())
      html += fmt::format("<details><summary>Stillborn ({}): they do not compile</summary>{}</details>",
                          count(run, "stillborn"), stillborn);
    html += "</section>";
  }
  return html;
}

std::string mutation_page(const std::vector<json>& runs, const Context& context) {
  std::string html = page_start("shadelab — mutation testing of the checks", Lang::en);  // the instructor's page
  html += "<header class=\"top\"><div class=\"inner\"><div><h1>shadelab — mutation testing of the checks</h1>"
          "<div class=\"sub\">the instructor's page: the mutants are lines of the reference · "
          "<a href=\"index.html\">report</a></div></div></div></header><main>";
  html += mutation_sections_html(runs);
  return html + page_end(context);
}

json load_mutate_json(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read this mutation result (write it with shadelab mutate LAB --json FILE)", file);
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw InputError(fmt::format("not JSON ({}): give a file written by shadelab mutate --json", e.what()), file);
  }
  if (!j.is_object() || j.value("schema", "") != kMutateSchema)
    throw InputError(fmt::format("not a mutation result (schema {} expected): give a file written by shadelab mutate "
                                 "--json",
                                 kMutateSchema),
                     file);
  return j;
}

}  // namespace shadelab::report
