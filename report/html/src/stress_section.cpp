// Stress results: read (load_stress_json), planned as plots, and as HTML; every string from the
// JSON goes through escape_markup.
#include "stress_section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "html_text.hpp"
#include "shadelab/error.hpp"
#include "shadelab/report.hpp"
#include "shadelab/text.hpp"
#include "shadelab/util.hpp"

namespace shadelab::report {
namespace {
using nlohmann::json;

std::string json_string(const json& object, const char* key, const std::string& fallback = {}) {
  if (!object.is_object()) return fallback;
  auto it = object.find(key);
  if (it == object.end() || it->is_null()) return fallback;
  if (it->is_string()) return it->get<std::string>();
  return it->dump();
}

double json_number(const json& object, const char* key, double fallback = 0) {
  if (!object.is_object()) return fallback;
  auto it = object.find(key);
  return it != object.end() && it->is_number() ? it->get<double>() : fallback;
}

std::string number_cell(const json& v, int digits) {
  return v.is_number() ? format_number(v.get<double>(), digits) : std::string("–");
}

// Errors span 1e-9 ... 1e2: three significant digits, not three decimals.
std::string sci_cell(const json& v) {
  return v.is_number() ? fmt::format("{:.3g}", v.get<double>()) : std::string("–");
}

std::string stress_title(const json& s) { return json_string(s, "title", json_string(s, "name")); }

// One input of one stress, as plotted.
struct Swept {
  const json* stress;
  const json* input;
};

// The inputs of a document grouped by label: one plot per label (÷ z and offset limiting share
// "view angle (deg)").
std::vector<std::pair<std::string, std::vector<Swept>>> by_label(const json& doc) {
  std::vector<std::pair<std::string, std::vector<Swept>>> out;
  // References into `doc` itself (value() would return copies): the groups point at its entries.
  static const json none = json::array();
  const json& stresses = doc.contains("stresses") && doc["stresses"].is_array() ? doc["stresses"] : none;
  for (const auto& s : stresses)
    for (const auto& in : s.contains("inputs") && s["inputs"].is_array() ? s["inputs"] : none) {
      const std::string label = json_string(in, "label", json_string(in, "name"));
      auto it = std::find_if(out.begin(), out.end(), [&](auto& g) { return g.first == label; });
      if (it == out.end()) {
        out.push_back({label, {}});
        it = out.end() - 1;
      }
      it->second.push_back({&s, &in});
    }
  return out;
}

// How the x axis shows a group's values: negative-only values by their magnitude, values that
// span more than three decades on a log axis (times 1 ... 1e7).
// Angles that go to grazing (0 ... 89.99°) by their distance from 90° on a log axis, where the
// breakdowns are.
struct Axis {
  bool negate = false, log = false, from_90 = false;
  double x(double v) const { return from_90 ? 90.0 - v : negate ? -v : v; }
};
Axis axis_for(const std::vector<Swept>& group) {
  double lo = INFINITY, hi = -INFINITY, smallest_positive = INFINITY;
  for (const Swept& w : group)
    for (const auto& p : w.input->value("points", json::array())) {
      double v = json_number(p, "value");
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  Axis a;
  if (lo >= 0 && hi < 90 && hi >= 89) {
    a.from_90 = a.log = true;
    return a;
  }
  a.negate = hi <= 0 && lo < 0;
  for (const Swept& w : group)
    for (const auto& p : w.input->value("points", json::array())) {
      double v = json_number(p, "value") * (a.negate ? -1 : 1);
      if (v > 0) smallest_positive = std::min(smallest_positive, v);
    }
  const double top = a.negate ? -lo : hi;
  a.log = (a.negate || lo >= 0) && std::isfinite(smallest_positive) && top / smallest_positive > 1e3;
  return a;
}

json series(const std::string& name, const std::string& style, std::vector<std::pair<double, double>> xy) {
  std::sort(xy.begin(), xy.end());
  json x = json::array(), y = json::array();
  for (auto& [a, b] : xy) x.push_back(a), y.push_back(b);
  return {{"name", name}, {"x", x}, {"y", y}, {"style", style}};
}

}  // namespace

std::vector<json> stress_plot_specs(const json& doc) {
  std::vector<json> specs;
  const std::string lab = json_string(doc, "lab");
  for (const auto& [label, group] : by_label(doc)) {
    const Axis axis = axis_for(group);
    const std::string x_label =
        axis.from_90 ? "90° − " + label + " (log: grazing to the left)" : axis.negate ? "−(" + label + ")" : label;
    json spec = {{"title", fmt::format("{} — stress: {}", lab, label)},
                 {"x_label", x_label},
                 {"y_label", "max |float − double|, max |value| (points)"},
                 {"kind", "line"},
                 {"log_x", axis.log},
                 {"log_y", true},
                 {"width", 760},
                 {"height", 400},
                 {"series", json::array()}};
    bool any_nan = false;
    json nan_spec = spec;
    nan_spec["title"] = fmt::format("{} — stress: NaN + Inf results against {}", lab, label);
    nan_spec["y_label"] = "NaN + Inf results (of the render's)";
    nan_spec["log_y"] = false;
    for (const Swept& w : group) {
      std::vector<std::pair<double, double>> error, value, nans;
      for (const auto& p : w.input->value("points", json::array())) {
        if (json_string(p, "outcome", "ok") != "ok") continue;
        const double x = axis.x(json_number(p, "value"));
        if (p["max_error"].is_number()) error.emplace_back(x, p["max_error"].get<double>());
        if (p["max_abs"].is_number()) value.emplace_back(x, p["max_abs"].get<double>());
        const double n = json_number(p, "nan_count") + json_number(p, "inf_count");
        any_nan = any_nan || n > 0;
        nans.emplace_back(x, n);
      }
      const std::string name = json_string(*w.stress, "name");
      spec["series"].push_back(series(name + ": error", "line", error));
      spec["series"].push_back(series(name + ": |value|", "points", value));
      nan_spec["series"].push_back(series(name, "line", nans));
    }
    specs.push_back(spec);
    if (any_nan) specs.push_back(nan_spec);
  }
  return specs;
}

std::vector<std::vector<PlotRef>> plan_stress_plots(const std::vector<json>& docs, PlotSet& plots) {
  std::vector<std::vector<PlotRef>> out;
  for (const json& doc : docs) {
    std::vector<PlotRef> refs;
    for (const json& spec : stress_plot_specs(doc)) refs.push_back({plots.add(spec), spec["title"].get<std::string>()});
    out.push_back(refs);
  }
  return out;
}

std::string stress_sections_html(const std::vector<json>& docs, const std::vector<std::vector<PlotRef>>& plots) {
  Page page;
  for (std::size_t d = 0; d < docs.size(); ++d) {
    const json& doc = docs[d];
    const std::string lab = json_string(doc, "lab");
    page.html += fmt::format("<section class=\"lab\" id=\"stress-{}\"><h2>Numerical stability — {}</h2>",
                             escape_markup(slug(lab)), escape_markup(lab));
    const json& run = doc.value("run", json::object());
    page.html += fmt::format(
        "<p class=\"muted\">shadelab stress on {} ({}): each exercise's float result beside the same formula in "
        "double precision, over extreme inputs. A value breaks down at a NaN or Inf, at a |value| over the "
        "stress's bound, or at an error against double over its bound.</p>",
        escape_markup(json_string(run, "gl_renderer")), escape_markup(json_string(run, "date")));
    // What breaks where: the lab's own explanation, then what this run found.
    page.html += "<ul>";
    for (const auto& s : doc.value("stresses", json::array())) {
      std::string found;
      for (const auto& in : s.value("inputs", json::array())) {
        const json& first = in["first_breakdown"];
        std::string why;
        for (const auto& p : in.value("points", json::array()))
          if (first.is_number() && json_number(p, "value") == first.get<double>()) why = json_string(p, "breakdown");
        found += fmt::format("{}{}: {}", found.empty() ? "" : "; ", escape_markup(json_string(in, "label")),
                             first.is_number()
                                 ? fmt::format("breaks down from {} ({})", number_cell(first, 6), escape_markup(why))
                                 : std::string("holds at every value"));
      }
      page.html += fmt::format("<li><b>{}</b> ({}, {}). {}{}</li>", escape_markup(stress_title(s)),
                               escape_markup(json_string(s, "exercise")), escape_markup(json_string(s, "source")),
                               escape_markup(json_string(s, "explain")),
                               found.empty() ? "" : " <span class=\"muted\">This run: " + found + ".</span>");
    }
    page.html += "</ul>";
    if (d < plots.size()) write_plots(page, plots[d], fmt::format("plots-stress-{}", d));
    for (const auto& s : doc.value("stresses", json::array())) {
      page.html += fmt::format(
          "<h3>{}</h3><table class=\"summary\"><thead><tr><th>input</th><th>value</th><th>NaN</th><th>Inf</th>"
          "<th>max |float − double|</th><th>max |value|</th><th>breakdown</th></tr></thead><tbody>",
          escape_markup(stress_title(s)));
      for (const auto& in : s.value("inputs", json::array()))
        for (const auto& p : in.value("points", json::array())) {
          const std::string breakdown = json_string(p, "breakdown");
          page.html += fmt::format(
              "<tr{}><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
              "<td class=\"num\">{}</td><td class=\"num\">{}</td><td>{}</td></tr>",
              breakdown.empty() ? "" : " style=\"font-weight:bold\"", escape_markup(json_string(in, "label")),
              number_cell(p["value"], 6), json_number(p, "nan_count"), json_number(p, "inf_count"),
              sci_cell(p["max_error"]), sci_cell(p["max_abs"]),
              breakdown.empty() ? "–" : escape_markup(breakdown));
        }
      page.html += "</tbody></table>";
    }
    page.html += "</section>";
  }
  return page.html;
}

json load_stress_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read the stress result; give a file written by `shadelab stress --json`", file);
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(std::string("not valid JSON: ") + e.what(), file);
  }
  if (!doc.is_object() || json_string(doc, "schema") != "shadelab.stress/1")
    throw InputError("not a shadelab stress result (expected \"schema\": \"shadelab.stress/1\")", file);
  if (!doc.value("stresses", json()).is_array())
    throw InputError("a stress result needs a \"stresses\" array: write it again with `shadelab stress --json`", file);
  return doc;
}

}  // namespace shadelab::report
