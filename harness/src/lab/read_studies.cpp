// Readers of the report's studies: [[showcase]] progressions and [[sweeps]] plots.
#include <fmt/format.h>

#include <algorithm>

#include "lab/readers.hpp"
#include "shadelab/metric_registry.hpp"

namespace shadelab {

const std::vector<std::string>& sweep_view_axes() {
  // What the sweep code moves the camera along instead of setting a uniform (grade's sweeps).
  static const std::vector<std::string> axes = {"polar_deg"};
  return axes;
}

namespace lab_detail {
namespace {

// One render of a study: { label, defines, variants, params }, params being uniforms of `program`.
RenderStep read_step(const toml::table& t, TableReader& parent, const std::string& where, Lab& lab,
                     const std::string& program) {
  TableReader r(t, parent.file(), where);
  RenderStep step;
  step.label = lab_text(r, lab, "label");
  step.defines = r.json_table("defines");
  step.variants = r.strings("variants");
  check_variants(lab, r, "variants", step.variants);
  if (const toml::table* params = r.table("params")) {
    step.params = to_json(*params);
    check_scalar_json(r, "params", step.params);
    check_uniform_keys(lab, r, "params", *params, program);
  }
  r.finish();
  return step;
}

// steps = [...] / series = [...]: an array of step tables, at least one.
std::vector<RenderStep> read_steps(TableReader& r, const std::string& key, const std::string& what, Lab& lab,
                                   const std::string& program) {
  const std::string example = "[{ label = \"flat\", defines = { TECHNIQUE = 0 } }]";
  const toml::array* a = r.inline_tables(key, example);
  if (!a || a->empty()) r.fail(key, fmt::format("is required: at least one {}, e.g. {} = {}", what, key, example));
  std::vector<RenderStep> out;
  for (auto&& e : *a) out.push_back(read_step(*e.as_table(), r, fmt::format("{} of {}", what, r.where()), lab, program));
  return out;
}

// What showcases and sweeps share: a name and title, and the program and view they render.
template <class Study>
void read_render_heading(TableReader& r, Lab& lab, Study& s) {
  s.name = r.str("name", {}, true);
  s.title = lab_text(r, lab, "title", s.name);
  s.program = r.str("program", "main");
  check_program(lab, r, "program", s.program);
  s.view = r.str("view", {}, true);
  check_view(lab, r, "view", s.view);
}

}  // namespace

void read_showcases(TableReader& top, Lab& lab) {
  for_each_array_table(top, "showcase", [&](TableReader& r) {
    ShowcaseSpec s;
    read_render_heading(r, lab, s);
    s.steps = read_steps(r, "steps", "a showcase step", lab, s.program);
    lab.showcases.push_back(s);
  });
}

void read_sweeps(TableReader& top, Lab& lab) {
  for_each_array_table(top, "sweeps", [&](TableReader& r) {
    SweepSpec s;
    read_render_heading(r, lab, s);
    // A misspelt axis would set a uniform nothing reads and plot flat lines: it must be a view
    // axis or a uniform of the program.
    s.axis = r.str("axis", "polar_deg");
    check_uniform_name_at(lab, s.axis, s.program, fmt::format("'axis' in {}", r.where()), r.line("axis"),
                          sweep_view_axes());
    s.metric = r.str("metric", "rmse");
    const MetricSpec* metric = find_metric(s.metric);
    if (!metric || metric->name != s.metric)
      r.fail("metric", fmt::format("use a metric of the registry: {}", metric_names()));
    s.compare = r.str("compare", "image");
    if (s.compare != "image" && s.compare != "values") r.fail("compare", "use image or values");
    if (s.compare == "values" && metric->display)
      r.fail("metric", fmt::format("compare = \"values\" takes a metric of raw floats ({}), not a display metric",
                                   metric_names([](const MetricSpec& m) { return !m.display; })));
    s.y_label = lab_text(r, lab, "y_label");
    s.values = r.numbers("values", 1, 1000);
    if (s.values.empty()) r.fail("values", "is required: the axis values to render, e.g. [0.0, 20.0, 40.0]");
    // Without a truth the series are compared with the program's render without defines.
    if (const toml::table* truth = r.table("truth"))
      s.truth = read_step(*truth, r, fmt::format("the truth of {}", r.where()), lab, s.program);
    s.series = read_steps(r, "series", "a sweep series", lab, s.program);
    if (const toml::table* params = r.table("params")) {
      s.params = to_json(*params);
      check_scalar_json(r, "params", s.params);
      check_uniform_keys(lab, r, "params", *params, s.program);
      if (s.params.contains(s.axis))
        r.fail("params", fmt::format("'{}' is the sweep's axis: its values come from 'values'", s.axis));
    }
    lab.sweeps.push_back(s);
  });
}

}  // namespace lab_detail
}  // namespace shadelab
