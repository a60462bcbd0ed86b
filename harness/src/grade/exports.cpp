// The grade result in the formats instructors' tools read: CSV (spreadsheets), JUnit XML (CI
// dashboards), Gradescope's results.json. All derive from the one JSON result; every string goes
// through shadelab/text.hpp, so a student's control bytes never reach a spreadsheet or a parser.
#include <fmt/format.h>

#include <cmath>

#include "shadelab/error.hpp"
#include "shadelab/grade.hpp"
#include "shadelab/text.hpp"

namespace shadelab {

namespace {

// Lets Excel read the file as UTF-8 (without it, "é" shows as "Ã©"); other readers skip it.
constexpr const char* kUtf8Bom = "\xEF\xBB\xBF";

std::string str(const nlohmann::json& object, const char* key) {
  auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// A check's run time in seconds, from the per-check stats the grader records (a refused check,
// which renders nothing, has none: 0).
double check_seconds(const nlohmann::json& check) {
  auto it = check.find("stats");
  if (it == check.end() || !it->is_object()) return 0.0;
  auto ms = it->find("wall_ms");
  return ms != it->end() && ms->is_number() ? ms->get<double>() / 1000.0 : 0.0;
}

// Everything a student needs to read about a check: the message, the compiler's diagnostics,
// then one line per view. Printable, newlines kept.
std::string check_details(const nlohmann::json& check) {
  std::string out = fmt::format("{}: {:.2f}/{:.2f} points{}", str(check, "status"), check["points"].get<double>(),
                                check["max_points"].get<double>(), check.value("bonus", false) ? " (bonus)" : "");
  if (std::string message = str(check, "message"); !message.empty()) out += "\n" + message;
  for (auto& d : check.value("diagnostics", nlohmann::json::array())) out += "\n" + str(d, "text");
  for (auto& v : check.value("views", nlohmann::json::array())) {
    out += fmt::format("\n  view {}: {}", str(v, "name"), str(v, "status"));
    if (std::string message = str(v, "message"); !message.empty()) out += " — " + message;
  }
  return printable(out);
}

}  // namespace

std::string grade_to_csv(const nlohmann::json& grade, bool utf8_bom) {
  std::string out = utf8_bom ? kUtf8Bom : "";
  out += "submission,lab,check,exercise,status,points,max_points,bonus,message\n";
  std::string submission = grade.value("submission", "");
  for (auto& lab : grade["labs"])
    for (auto& c : lab["checks"])
      out += fmt::format("{},{},{},{},{},{:.4f},{:.4f},{},{}\n", csv_field(submission),
                         csv_field(lab["lab"].get<std::string>()), csv_field(c["name"].get<std::string>()),
                         csv_field(c["exercise"].get<std::string>()), csv_field(c["status"].get<std::string>()),
                         c["points"].get<double>(), c["max_points"].get<double>(), c["bonus"].get<bool>() ? 1 : 0,
                         csv_field(c["message"].get<std::string>()));
  return out;
}

// Jenkins xunit / GitLab junit-10 shape (tests/junit-10.xsd): a fail is a <failure>, a timeout or a
// crash an <error> (the harness stopped the render: not a wrong answer), a skip <skipped/>; the
// attribute holds one line, the element the whole story.
std::string grade_to_junit(const nlohmann::json& grade) {
  struct Counts {
    int tests = 0, failures = 0, errors = 0, skipped = 0;
    double seconds = 0;
  };
  auto is_error = [](const std::string& st) { return st == "timeout" || st == "crash"; };
  Counts all;
  std::string suites;
  for (auto& lab : grade["labs"]) {
    Counts n;
    std::string cases;
    const std::string lab_name = escape_markup(str(lab, "lab"));
    for (auto& c : lab["checks"]) {
      const std::string st = str(c, "status");
      const double seconds = check_seconds(c);
      ++n.tests;
      n.seconds += seconds;
      cases += fmt::format("    <testcase name=\"{}\" classname=\"{}\" time=\"{:.3f}\">", escape_markup(str(c, "name")),
                           lab_name, seconds);
      const std::string message = escape_markup(printable(str(c, "message"), false));
      const std::string body = escape_markup(check_details(c));
      if (st == "fail") {
        ++n.failures;
        cases += fmt::format("\n      <failure message=\"{}\" type=\"fail\">{}</failure>\n    ", message, body);
      } else if (is_error(st)) {
        ++n.errors;
        cases += fmt::format("\n      <error message=\"{}\" type=\"{}\">{}</error>\n    ", message, st, body);
      } else if (st == "skip") {
        ++n.skipped;
        cases += fmt::format("\n      <skipped message=\"{}\"/>\n    ", message);
      } else if (st == "warn") {
        cases += fmt::format("\n      <system-out>{}</system-out>\n    ", body);
      }
      cases += "</testcase>\n";
    }
    suites += fmt::format(
        "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"{}\" time=\"{:.3f}\">\n{}"
        "  </testsuite>\n",
        lab_name, n.tests, n.failures, n.errors, n.skipped, n.seconds, cases);
    all.tests += n.tests, all.failures += n.failures, all.errors += n.errors, all.seconds += n.seconds;
  }
  // The root carries no `skipped`: junit-10.xsd allows none there.
  return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<testsuites name=\"shadelab\" tests=\"{}\" failures=\"{}\" errors=\"{}\" time=\"{:.3f}\">\n{}"
                     "</testsuites>\n",
                     all.tests, all.failures, all.errors, all.seconds, suites);
}

const char* to_string(GradescopeVisibility visibility) {
  switch (visibility) {
    case GradescopeVisibility::hidden: return "hidden";
    case GradescopeVisibility::after_due_date: return "after_due_date";
    case GradescopeVisibility::after_published: return "after_published";
    case GradescopeVisibility::visible: return "visible";
  }
  throw InternalError("unknown Gradescope visibility");
}

// Gradescope's autograder specification: the top-level score is authoritative; a bonus check
// is extra credit, a test with max_score 0 (and the tag "bonus") whose score Gradescope adds on
// top of the assignment's points.
nlohmann::json grade_to_gradescope(const nlohmann::json& grade, GradescopeVisibility visibility) {
  const char* shown = to_string(visibility);
  nlohmann::json tests = nlohmann::json::array();
  std::string summary;
  int lab_number = 0;
  for (auto& lab : grade["labs"]) {
    ++lab_number;
    int check_number = 0;
    summary += fmt::format("{}: {:.2f} / {:.2f}\n", printable(str(lab, "lab")), lab["score"].get<double>(),
                           lab["max_score"].get<double>());
    for (auto& c : lab["checks"]) {
      ++check_number;
      const std::string st = str(c, "status");
      const bool bonus = c.value("bonus", false);
      nlohmann::json tags = {printable(str(lab, "lab")), printable(str(c, "exercise"))};
      if (bonus) tags.push_back("bonus");
      tests.push_back({{"name", printable(fmt::format("{}/{}", str(lab, "lab"), str(c, "name")), false)},
                       {"number", fmt::format("{}.{}", lab_number, check_number)},
                       {"score", c["points"]},
                       {"max_score", bonus ? 0.0 : c["max_points"].get<double>()},
                       {"tags", tags},
                       {"visibility", shown},
                       {"status", st == "pass" || st == "warn" ? "passed" : "failed"},
                       {"output", check_details(c)}});
    }
  }
  double seconds = 0;
  if (auto it = grade.find("stats"); it != grade.end() && it->is_object()) seconds = std::round(it->value("wall_ms", 0.0)) / 1000.0;
  summary += fmt::format("score {:.2f} / {:.2f}", grade["score"].get<double>(), grade["max_score"].get<double>());
  return {{"score", grade["score"]},
          {"execution_time", seconds},
          {"output", summary},
          {"visibility", shown},
          {"stdout_visibility", shown},
          {"tests", tests}};
}

}  // namespace shadelab
