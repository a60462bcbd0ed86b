// The grade result in the formats instructors' tools read: CSV (spreadsheets), JUnit XML (CI
// dashboards), Gradescope's results.json. All derive from the one JSON result; every string goes
// through shadelab/text.hpp, so a student's control bytes never reach a spreadsheet or a parser.
#include <fmt/format.h>

#include "shadelab/grade.hpp"
#include "shadelab/text.hpp"

namespace shadelab {


std::string grade_to_csv(const nlohmann::json& grade) {
  std::string out = "submission,lab,check,exercise,status,points,max_points,bonus,message\n";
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

std::string grade_to_junit(const nlohmann::json& grade) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"shadelab\">\n";
  for (auto& lab : grade["labs"]) {
    int failures = 0, skipped = 0;
    for (auto& c : lab["checks"]) {
      std::string st = c["status"];
      failures += st == "fail" || st == "timeout" || st == "crash";
      skipped += st == "skip";
    }
    out += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" skipped=\"{}\">\n",
                       escape_markup(lab["lab"].get<std::string>()), lab["checks"].size(), failures, skipped);
    for (auto& c : lab["checks"]) {
      std::string st = c["status"], msg = c["message"];
      out += fmt::format("    <testcase classname=\"{}\" name=\"{}\">", escape_markup(lab["lab"].get<std::string>()),
                         escape_markup(c["name"].get<std::string>()));
      if (st == "fail" || st == "timeout" || st == "crash")
        out += fmt::format("<failure type=\"{}\" message=\"{}\">{:.2f}/{:.2f} points</failure>", escape_markup(st), escape_markup(msg),
                           c["points"].get<double>(), c["max_points"].get<double>());
      else if (st == "skip")
        out += fmt::format("<skipped message=\"{}\"/>", escape_markup(msg));
      else if (st == "warn")
        out += fmt::format("<system-out>warn: {}</system-out>", escape_markup(msg));
      out += "</testcase>\n";
    }
    out += "  </testsuite>\n";
  }
  return out + "</testsuites>\n";
}

nlohmann::json grade_to_gradescope(const nlohmann::json& grade) {
  nlohmann::json tests = nlohmann::json::array();
  for (auto& lab : grade["labs"])
    for (auto& c : lab["checks"]) {
      std::string st = c["status"];
      tests.push_back({{"name", fmt::format("{}: {}", lab["lab"].get<std::string>(), c["name"].get<std::string>())},
                       {"score", c["points"]},
                       {"max_score", c["bonus"].get<bool>() ? 0.0 : c["max_points"].get<double>()},
                       {"status", st == "pass" || st == "warn" ? "passed" : "failed"},
                       {"output", printable(c["message"].get<std::string>())}});
    }
  return {{"score", grade["score"]}, {"tests", tests}};
}

}  // namespace shadelab
