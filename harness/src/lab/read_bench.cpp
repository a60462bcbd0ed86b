// [[bench]] and [[stress]]: the parts of lab.toml that bench and stress read. Each table is
// checked for unknown keys like the rest of lab.toml, so a typo names its file and line.
#include "lab/read_bench.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "lab/table_reader.hpp"
#include "shadelab/error.hpp"

namespace shadelab {
namespace {

using lab_detail::line_of;  // the shared readers' (table_reader.hpp)
using lab_detail::to_json;

// A table whose keys are checked: every key read is known, finish() rejects the others.
class Keys {
public:
  Keys(const toml::table& t, const Lab& lab, std::string where) : t_(t), lab_(lab), where_(std::move(where)) {}
  const toml::node* get(const std::string& key) {
    known_.insert(key);
    return t_.get(key);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const toml::node* n = t_.get(key);
    throw InputError(fmt::format("'{}' in {}: {}", key, where_, what), lab_.toml_file, n ? line_of(*n) : line_of(t_));
  }
  std::string str(const std::string& key, std::string fallback = {}, bool required = false) {
    const toml::node* n = get(key);
    if (!n) {
      if (required) fail(key, "is required");
      return fallback;
    }
    auto v = n->value_exact<std::string>();
    if (!v) fail(key, "must be a string");
    return *v;
  }
  int integer(const std::string& key, int fallback, int lo, int hi) {
    const toml::node* n = get(key);
    if (!n) return fallback;
    auto v = n->value_exact<int64_t>();
    if (!v || *v < lo || *v > hi) fail(key, fmt::format("must be an integer between {} and {}", lo, hi));
    return int(*v);
  }
  std::optional<double> number(const std::string& key) {
    const toml::node* n = get(key);
    if (!n) return std::nullopt;
    auto v = n->value<double>();
    if (!v || !std::isfinite(*v)) fail(key, "must be a finite number");
    return *v;
  }
  std::vector<double> numbers(const std::string& key, bool required) {
    const toml::node* n = get(key);
    if (!n) {
      if (required) fail(key, "is required (an array of numbers)");
      return {};
    }
    const toml::array* a = n->as_array();
    if (!a || a->empty()) fail(key, "must be a non-empty array of numbers");
    std::vector<double> out;
    for (auto&& e : *a) {
      auto v = e.value<double>();
      if (!v || !std::isfinite(*v)) fail(key, "must hold finite numbers only");
      out.push_back(*v);
    }
    return out;
  }
  std::vector<std::string> strings(const std::string& key) {
    const toml::node* n = get(key);
    if (!n) return {};
    const toml::array* a = n->as_array();
    if (!a) fail(key, "must be an array of strings");
    std::vector<std::string> out;
    for (auto&& e : *a) {
      auto v = e.value_exact<std::string>();
      if (!v) fail(key, "must hold strings only");
      out.push_back(*v);
    }
    return out;
  }
  nlohmann::json json_table(const std::string& key) {
    const toml::node* n = get(key);
    if (!n) return nlohmann::json::object();
    if (!n->as_table()) fail(key, "must be a table { name = value, ... }");
    return to_json(*n);
  }
  std::optional<std::array<int, 2>> resolution() {
    const toml::node* n = get("resolution");
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    std::array<int, 2> out{};
    if (!a || a->size() != 2) fail("resolution", "must be [width, height]");
    for (int i = 0; i < 2; ++i) {
      auto v = (*a)[std::size_t(i)].value_exact<int64_t>();
      if (!v || *v < 1 || *v > 4096) fail("resolution", "must be two integers between 1 and 4096");
      out[std::size_t(i)] = int(*v);
    }
    return out;
  }
  void program(const std::string& key, const std::string& name) {
    if (std::none_of(lab_.draws.begin(), lab_.draws.end(), [&](const DrawSpec& d) { return d.program == name; }))
      fail(key, fmt::format("no [[draws]] has program = \"{}\"", name));
  }
  void view(const std::string& key, const std::string& name) {
    if (!lab_.views.count(name)) {
      std::vector<std::string> names;
      for (auto& [n, v] : lab_.views) names.push_back(n);
      fail(key, fmt::format("no [views.{}] (views: {})", name, fmt::join(names, ", ")));
    }
  }
  void exercise(const std::string& key, const std::string& name) {
    if (!lab_.find_exercise(name)) fail(key, fmt::format("no [[exercises]] named '{}'", name));
  }
  void variants(const std::string& key, const std::vector<std::string>& names) {
    for (auto& v : names)
      if (!lab_.find_variant(v)) fail(key, fmt::format("no [[variants]] named '{}'", v));
  }
  void finish() const {
    for (auto&& [key, node] : t_)
      if (!known_.count(std::string(key.str())))
        throw InputError(fmt::format("unknown key '{}' in {} (known keys: {})", std::string(key.str()), where_,
                                     fmt::join(known_, ", ")),
                         lab_.toml_file, line_of(node));
  }
  const toml::table& table() const { return t_; }

private:
  const toml::table& t_;
  const Lab& lab_;
  std::string where_;
  std::set<std::string> known_;
};

const toml::table& as_table(const toml::node& node, const Lab& lab, const std::string& where) {
  if (!node.as_table()) throw InputError(fmt::format("{} must be a table {{ ... }}", where), lab.toml_file, line_of(node));
  return *node.as_table();
}

RenderStep read_step(Keys& k) {
  RenderStep s;
  s.label = k.str("label");
  s.defines = k.json_table("defines");
  s.variants = k.strings("variants");
  k.variants("variants", s.variants);
  s.params = k.json_table("params");
  return s;
}

// kind = "define" | "uniform" | "polar_deg"; name (not for polar_deg); values.
void read_sweep(Keys& k, std::string& kind, std::string& name, std::vector<double>& values) {
  kind = k.str("kind", {}, true);
  if (kind != "define" && kind != "uniform" && kind != "polar_deg")
    k.fail("kind", fmt::format("'{}': use define, uniform or polar_deg", kind));
  name = k.str("name", {}, kind != "polar_deg");
  values = k.numbers("values", true);
  if (kind == "polar_deg")
    for (double v : values)
      if (v < 0 || v >= 90) k.fail("values", "polar angles must be in [0, 90) degrees");
}

const toml::array* tables(const toml::table& root, const std::string& key, const Lab& lab) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    throw InputError(fmt::format("'{}' must be written as [[{}]] tables", key, key), lab.toml_file, line_of(*n));
  return a;
}

}  // namespace

void read_bench_tables(const toml::table& root, Lab& lab) {
  if (const toml::array* a = tables(root, "bench", lab))
    for (auto&& node : *a) {
      Keys k(*node.as_table(), lab, "[[bench]]");
      BenchSpec b;
      b.line = line_of(node);
      b.name = k.str("name", {}, true);
      b.title = k.str("title", b.name);
      b.program = k.str("program", "main");
      k.program("program", b.program);
      b.view = k.str("view", {}, true);
      k.view("view", b.view);
      b.params = k.json_table("params");
      b.resolution = k.resolution();
      b.warmup = k.integer("warmup", 2, 0, 100);
      b.repeats = k.integer("repeats", 7, 1, 1000);
      b.metric = k.str("metric", "flip_mean");
      if (b.metric != "flip_mean" && b.metric != "rmse" && b.metric != "max_abs")
        k.fail("metric", "the error the Pareto front uses: flip_mean, rmse or max_abs");
      const toml::node* truth = k.get("truth");
      if (!truth) k.fail("truth", "is required: the ground-truth render { defines = ..., variants = [...] }");
      Keys tk(as_table(*truth, lab, "a bench's truth"), lab, "a bench's truth");
      b.truth = read_step(tk);
      tk.finish();
      const toml::node* techniques = k.get("techniques");
      if (!techniques || !techniques->as_array() || techniques->as_array()->empty())
        k.fail("techniques", "is required: an array of { label, defines, sweep = { kind, name, values } }");
      for (auto&& e : *techniques->as_array()) {
        Keys t(as_table(e, lab, "a bench technique"), lab, "a bench technique");
        BenchTechnique tech;
        tech.step = read_step(t);
        if (tech.step.label.empty()) t.fail("label", "is required (the series' name in tables and plots)");
        tech.exercise = t.str("exercise");
        if (!tech.exercise.empty()) t.exercise("exercise", tech.exercise);
        if (const toml::node* sw = t.get("sweep")) {
          Keys s(as_table(*sw, lab, "a technique's sweep"), lab, "a technique's sweep");
          read_sweep(s, tech.sweep_kind, tech.sweep_name, tech.values);
          s.finish();
        }
        t.finish();
        b.techniques.push_back(std::move(tech));
      }
      k.finish();
      lab.benches.push_back(std::move(b));
    }
  if (const toml::array* a = tables(root, "stress", lab))
    for (auto&& node : *a) {
      Keys k(*node.as_table(), lab, "[[stress]]");
      StressSpec s;
      s.line = line_of(node);
      s.name = k.str("name", {}, true);
      s.title = k.str("title", s.name);
      s.explain = k.str("explain");
      s.exercise = k.str("exercise", {}, true);
      k.exercise("exercise", s.exercise);
      s.program = k.str("program", "main");
      k.program("program", s.program);
      s.view = k.str("view", lab.views.empty() ? "" : lab.views.begin()->first);  // a probe ignores it
      k.view("view", s.view);
      s.defines = k.json_table("defines");
      s.params = k.json_table("params");
      s.resolution = k.resolution();
      if (auto v = k.number("bound")) s.bound = *v;
      s.finite_max = k.number("finite_max");
      s.period = k.number("period");
      if (s.period && !(*s.period > 0)) k.fail("period", "must be > 0");
      const toml::node* inputs = k.get("inputs");
      if (!inputs || !inputs->as_array() || inputs->as_array()->empty())
        k.fail("inputs", "is required: an array of { kind, name, values }");
      for (auto&& e : *inputs->as_array()) {
        Keys t(as_table(e, lab, "a stress input"), lab, "a stress input");
        StressInput in;
        in.label = t.str("label");
        read_sweep(t, in.kind, in.name, in.values);
        in.params = t.json_table("params");
        if (in.label.empty()) in.label = in.kind == "polar_deg" ? "view angle (deg)" : in.name;
        t.finish();
        s.inputs.push_back(std::move(in));
      }
      k.finish();
      lab.stresses.push_back(std::move(s));
    }
  link_stress_checks(lab);
}

void link_stress_checks(Lab& lab) {
  for (CheckSpec& c : lab.checks) {
    if (c.compare != "stress") continue;
    auto s = std::find_if(lab.stresses.begin(), lab.stresses.end(), [&](const StressSpec& x) { return x.name == c.stress; });
    if (s == lab.stresses.end()) {
      std::vector<std::string> names;
      for (auto& x : lab.stresses) names.push_back(x.name);
      throw InputError(fmt::format("'stress' in [[checks]] '{}': no [[stress]] named '{}' ({})", c.name, c.stress,
                                   names.empty() ? std::string("the lab declares none: add one")
                                                 : fmt::format("it has: {}", fmt::join(names, ", "))),
                       lab.toml_file, c.line);
    }
    if (s->exercise != c.exercise)
      throw InputError(fmt::format("[[checks]] '{}' grades exercise {}, but its [[stress]] '{}' stresses {}: give the "
                                   "check exercise = \"{}\"",
                                   c.name, c.exercise, s->name, s->exercise, s->exercise),
                       lab.toml_file, c.line);
    // Each input value is one "view" of the check: a define would need one program per value.
    for (const StressInput& in : s->inputs)
      if (in.kind == "define")
        throw InputError(fmt::format("[[checks]] '{}': its [[stress]] '{}' sweeps the define {}; a graded stress "
                                     "sweeps uniforms or polar_deg only (declare another [[stress]] for the check)",
                                     c.name, s->name, in.name),
                         lab.toml_file, c.line);
    c.program = s->program;
    c.defines = s->defines;
    c.resolution = s->resolution.value_or(std::array<int, 2>{16, 16});
    c.views.clear();
    c.random_views = 0;
    c.params = {nlohmann::json::object()};
  }
}

}  // namespace shadelab
