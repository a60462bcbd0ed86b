// Readers of what is graded: [[exercises]], [[variants]], [[checks]] (with their thresholds).
#include <fmt/format.h>

#include <algorithm>

#include "lab/readers.hpp"
#include "shadelab/metric_registry.hpp"

namespace shadelab::lab_detail {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> exercise_names(const Lab& lab) {
  std::vector<std::string> out;
  for (auto& e : lab.exercises) out.push_back(e.name);
  return out;
}

Thresholds read_thresholds(TableReader& parent, const std::string& key) {
  Thresholds out;
  const toml::table* t = parent.table(key);
  if (!t) return out;
  TableReader r(*t, parent.file(), key);
  // The keys are the metric registry's (ssim_min, rmse_max, ...); the NaN/Inf counts have nan_max.
  for (const MetricSpec& m : metric_registry()) {
    if (m.use == MetricUse::compare_only || m.raw) continue;
    const std::string key = m.threshold_key();
    if (r.node(key)) out.limits[std::string(m.name)] = r.num(key, 0.0);
  }
  out.tolerance = r.num("tolerance", out.tolerance);
  out.nan_max = r.num("nan_max", out.nan_max);
  r.finish();
  return out;
}

// params = [{}, { height_scale = 0.12 }]: uniform sets of the check's program.
std::vector<nlohmann::json> read_param_sets(TableReader& r, const Lab& lab, const std::string& program) {
  const toml::array* arr = r.inline_tables("params", "[{}, { height_scale = 0.1 }]");
  if (!arr) return {nlohmann::json::object()};
  std::vector<nlohmann::json> sets;
  for (auto&& e : *arr) {
    sets.push_back(to_json(e));
    check_scalar_json(r, "params", sets.back());
    check_uniform_keys(lab, r, "params", *e.as_table(), program);
  }
  if (sets.empty()) sets.push_back(nlohmann::json::object());
  return sets;
}

}  // namespace

void read_exercises(TableReader& top, Lab& lab) {
  for_each_array_table(top, "exercises", [&](TableReader& r) {
    ExerciseSpec e;
    e.name = r.str("name", {}, true);
    e.file = r.str("file", {}, true);
    if (fs::path(e.file).has_parent_path())
      r.fail("file", "must be a bare file name (the exercise files sit in the submission's lab folder)");
    e.title = lab_text(r, lab, "title", e.name);
    e.signature = r.str("signature", {}, true);
    if (e.signature.find_first_of("{}#\n") != std::string::npos || e.signature.find('(') == std::string::npos)
      r.fail("signature", "must be one or more function prototypes separated by `;`, e.g. \"vec3 f(vec2 uv)\"");
    if (lab.find_exercise(e.name)) r.fail("name", fmt::format("exercise '{}' is defined twice", e.name));
    lab.exercises.push_back(e);
  });
}

void read_variants(TableReader& top, Lab& lab) {
  for_each_array_table(top, "variants", [&](TableReader& r) {
    VariantSpec v;
    v.name = r.str("name", {}, true);
    v.exercise = r.str("exercise", {}, true);
    if (!lab.find_exercise(v.exercise))
      r.fail("exercise",
             fmt::format("no exercise named '{}'{}", v.exercise, did_you_mean(v.exercise, exercise_names(lab))));
    v.file = lab_path(r, lab.dir, "file", true);
    v.text = lab_text(r, lab, "text");
    if (lab.find_variant(v.name)) r.fail("name", fmt::format("variant '{}' is defined twice", v.name));
    lab.variants.push_back(v);
  });
}

void read_checks(TableReader& top, Lab& lab) {
  for_each_array_table(top, "checks", [&](TableReader& r) {
    CheckSpec c;
    c.line = r.line();
    c.name = r.str("name", {}, true);
    c.exercise = r.str("exercise", {}, true);
    if (c.exercise != "all" && !lab.find_exercise(c.exercise))
      r.fail("exercise", fmt::format("no exercise named '{}'{} (or use \"all\")", c.exercise,
                                     did_you_mean(c.exercise, exercise_names(lab))));
    c.compare = r.str("compare", "image");
    if (c.compare != "image" && c.compare != "values" && c.compare != "stress")
      r.fail("compare", "use image, values or stress");
    if (c.compare == "stress") {
      // Everything it renders is its [[stress]]'s (read later: link_stress_checks fills it in).
      for (const char* key : {"program", "defines", "views", "random_views", "random_polar_deg", "random_azimuth_deg", "params", "resolution", "require",
                              "expect", "accept"})
        if (r.node(key))
          r.fail(key, fmt::format("a stress check takes no '{}': its program, inputs and bounds are those of the "
                                  "[[stress]] it names (stress = \"...\")",
                                  key));
      c.stress = r.str("stress", {}, true);
      if (c.exercise == "all") r.fail("exercise", "a stress check grades one exercise: the one its [[stress]] names");
      c.points = r.num("points", 1.0);
      if (c.points < 0) r.fail("points", "must be >= 0 (a check cannot take points away)");
      c.bonus = r.boolean("bonus", false);
      c.hint = lab_text(r, lab, "hint");
      for (auto& other : lab.checks)
        if (other.name == c.name) r.fail("name", fmt::format("check '{}' is defined twice", c.name));
      lab.checks.push_back(c);
      return;
    }
    if (r.node("stress")) r.fail("stress", "only a check with compare = \"stress\" names a [[stress]]");
    c.program = r.str("program", "main");
    check_program(lab, r, "program", c.program);
    c.defines = r.json_table("defines");
    c.views = r.strings("views");
    for (auto& v : c.views) check_view(lab, r, "views", v);
    c.random_views = r.integer("random_views", 0, 0, 1000);
    if (c.random_views > 0 && !lab.random_views) r.fail("random_views", "needs a [random_views] table");
    if (c.views.empty() && c.random_views == 0) r.fail("views", "a check needs at least one view");
    // random_polar_deg / random_azimuth_deg: this check's random views inside [random_views]' ranges.
    auto narrower = [&](const char* key, const std::array<float, 2>& lab_range, std::optional<std::array<float, 2>>& out) {
      if (!r.node(key)) return;
      if (c.random_views == 0) r.fail(key, "narrows the check's random views, but it has none (random_views = N)");
      auto v = r.numbers(key, 2, 2, {lab_range[0], lab_range[1]});
      if (v[0] > v[1]) r.fail(key, fmt::format("[{}, {}] is not a range: give [min, max]", v[0], v[1]));
      if (v[0] < lab_range[0] || v[1] > lab_range[1])
        r.fail(key, fmt::format("[{}, {}] leaves [random_views]' range [{}, {}]: narrow it, or widen the lab's", v[0],
                                v[1], lab_range[0], lab_range[1]));
      out = std::array<float, 2>{float(v[0]), float(v[1])};
    };
    if (lab.random_views) {
      narrower("random_polar_deg", lab.random_views->polar_deg, c.random_polar_deg);
      narrower("random_azimuth_deg", lab.random_views->azimuth_deg, c.random_azimuth_deg);
    }
    c.params = read_param_sets(r, lab, c.program);
    if (r.node("resolution")) c.resolution = read_resolution(r, lab.resolution);
    c.points = r.num("points", 1.0);
    if (c.points < 0) r.fail("points", "must be >= 0 (a check cannot take points away)");
    c.bonus = r.boolean("bonus", false);
    c.hint = lab_text(r, lab, "hint");
    c.require = read_thresholds(r, "require");
    c.expect = read_thresholds(r, "expect");
    if (c.require.empty()) r.fail("require", "a check needs at least one threshold (e.g. ssim_min)");
    c.accept = r.strings("accept");
    check_variants(lab, r, "accept", c.accept);
    for (auto& name : c.accept) {
      const VariantSpec* v = lab.find_variant(name);
      if (c.exercise != "all" && v->exercise != c.exercise)
        r.fail("accept", fmt::format("variant '{}' replaces exercise {}, not this check's {}: a check accepts only "
                                     "variants of what it grades",
                                     name, v->exercise, c.exercise));
    }
    for (auto& other : lab.checks)
      if (other.name == c.name) r.fail("name", fmt::format("check '{}' is defined twice", c.name));
    lab.checks.push_back(c);
  });
}

void read_mistakes(TableReader& top, Lab& lab) {
  std::vector<std::string> check_names;
  for (auto& c : lab.checks) check_names.push_back(c.name);
  for_each_array_table(top, "mistakes", [&](TableReader& r) {
    MistakeSpec m;
    m.line = r.line();
    m.name = r.str("name", {}, true);
    // The name is a folder: mistakes/<name>/.
    if (m.name.empty() || m.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      r.fail("name", "must be lower-case letters, digits and _ (it names the folder mistakes/<name>/)");
    for (auto& other : lab.mistakes)
      if (other.name == m.name) r.fail("name", fmt::format("mistake '{}' is defined twice", m.name));
    m.exercise = r.str("exercise", {}, true);
    const ExerciseSpec* e = lab.find_exercise(m.exercise);
    if (!e)
      r.fail("exercise",
             fmt::format("no exercise named '{}'{}", m.exercise, did_you_mean(m.exercise, exercise_names(lab))));
    m.file = lab.dir / "mistakes" / m.name / e->file;
    if (!fs::is_regular_file(m.file))
      r.fail("name", fmt::format("no file {}: a mistake is the reference's {} with the mistake in it, kept there",
                                 m.file.string(), e->file));
    m.text = lab_text(r, lab, "text", {}, true);
    if (m.text.empty()) r.fail("text", "must say what the mistake is and why it is wrong");
    m.checks = r.strings("checks");
    for (auto& name : m.checks) {
      auto it = std::find_if(lab.checks.begin(), lab.checks.end(), [&](const CheckSpec& c) { return c.name == name; });
      if (it == lab.checks.end())
        r.fail("checks", fmt::format("no check named '{}'{}", name, did_you_mean(name, check_names)));
      if (it->exercise != "all" && it->exercise != m.exercise)
        r.fail("checks", fmt::format("check '{}' grades exercise {}, which this mistake ({}) does not touch", name,
                                     it->exercise, m.exercise));
    }
    lab.mistakes.push_back(m);
  });
}

}  // namespace shadelab::lab_detail
