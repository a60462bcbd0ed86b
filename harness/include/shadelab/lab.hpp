// A lab as data: everything lab.toml declares (see labs/SCHEMA.md), validated on load.
#pragma once
#include <array>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "shadelab/assets.hpp"
#include "shadelab/messages.hpp"

namespace shadelab {

// A texture bound to the sampler uniform `name`: generated (request) or loaded (file).
struct TextureSpec {
  std::string name;
  TextureRequest request;                 // when generated
  std::filesystem::path file;             // when loaded (absolute, inside the lab folder)
  std::string format = "rgba8";
  std::string wrap = "repeat";
  std::string filter = "trilinear";
  std::string layers_uniform;             // animated arrays: the uniform that selects layers
  double layers_rate = 0.0;               // layers per unit of that uniform
  std::string layers_rate_uniform;        // or the uniform that holds that rate (the one the shader reads)
};

// A mesh: generated or loaded from an OBJ inside the lab folder.
struct MeshSpec {
  std::string name;
  std::string generator;
  nlohmann::json params = nlohmann::json::object();
  std::filesystem::path file;
};

// A camera (and optional light and uniform overrides).
struct ViewSpec {
  std::string name;
  glm::vec3 eye{0, 0, 2}, target{0}, up{0, 1, 0};
  float fov_deg = 45.0f;
  std::optional<glm::vec3> light;
  nlohmann::json params = nlohmann::json::object();
  int line = 0;                                       // of its [views.<name>] table in lab.toml
};

// Ranges seeded random views are drawn from.
struct RandomViewSpec {
  glm::vec3 target{0}, axis{0, 0, 1};
  std::array<float, 2> polar_deg{0, 70}, azimuth_deg{0, 360}, distance{2, 2};
  float fov_deg = 45.0f;
  nlohmann::json param_ranges = nlohmann::json::object();   // uniform → [min, max]
  // Uniforms given a seed (an integer 1..65535 as a float) per random view, from a stream of their
  // own: a probe glue draws its random inputs from it, and adding one moves no other draw.
  std::vector<std::string> seed_uniforms;
  int line = 0;                                              // of [random_views] in lab.toml
};

// One draw of a program: mesh, glue shaders, state.
struct DrawSpec {
  std::string program, mesh;
  std::filesystem::path vertex, fragment;    // absolute, inside the lab folder
  glm::mat4 model{1.0f};
  bool depth_test = true, depth_write = true;
  std::string blend = "none", cull = "none";
};

// An exercise: a file of the submission holding the named function(s).
struct ExerciseSpec {
  std::string name, file, title;
  std::string signature;  // the function prototype(s), `;`-separated: what the glue and other exercises call
  // The prototypes as GLSL declarations ("vec3 f(vec2 uv);\n" per function).
  std::string declarations() const;
};

// An alternative implementation of an exercise kept in the lab folder.
struct VariantSpec {
  std::string name, exercise;
  std::filesystem::path file;
  std::string text;   // what it is, for the message of a check that accepts it ("the lab text's planes")
};

// A known mistake: the reference's file of `exercise` with one error, and what to tell a student
// whose failing check looks like it.
struct MistakeSpec {
  std::string name, exercise;
  std::filesystem::path file;        // labs/<lab>/mistakes/<name>/<the exercise's file>
  std::vector<std::string> checks;   // the checks it must lose points on (the suite proves it)
  std::string text;                  // names the mistake and why it is wrong, not the answer
  int line = 0;                      // of its [[mistakes]] table
};

// Metric thresholds of a check: metric name (shadelab/metric_registry.hpp) -> limit, a minimum
// or a maximum as the registry says (lab.toml's ssim_min = 0.98 is {"ssim", 0.98}); absent = not tested.
struct Thresholds {
  std::map<std::string, double> limits;
  double tolerance = 0.01;
  double nan_max = 0.0;
  bool empty() const { return limits.empty(); }
  bool has(const std::string& metric) const { return limits.count(metric) > 0; }
};

// A check: exercise × views × parameter sets × thresholds × points. A stress check (compare =
// "stress") instead renders its [[stress]]'s inputs, one "view" per input value, and fails the
// values where the exercise's float result breaks down (NaN/Inf, |value| or error over a bound).
struct CheckSpec {
  std::string name, exercise, program, compare = "image", hint;
  std::string stress;                // compare = "stress": the [[stress]] it grades (program, defines,
                                     // resolution and inputs are that stress's)
  int line = 0;                      // of its [[checks]] table
  nlohmann::json defines = nlohmann::json::object();
  std::vector<std::string> views;
  int random_views = 0;
  // Narrower ranges than [random_views]' for this check's random views (where its exercise shows).
  std::optional<std::array<float, 2>> random_polar_deg, random_azimuth_deg;
  std::vector<nlohmann::json> params{nlohmann::json::object()};
  std::optional<std::array<int, 2>> resolution;
  double points = 1.0;
  bool bonus = false;
  Thresholds require, expect;
  std::vector<std::string> accept;   // [[variants]] as correct as the reference
};

// A step of a showcase: one reference render with defines and variants.
struct RenderStep {
  std::string label;
  nlohmann::json defines = nlohmann::json::object();
  std::vector<std::string> variants;
  nlohmann::json params = nlohmann::json::object();
};

// The report's "effect of the technique" progression.
struct ShowcaseSpec {
  std::string name, title, program, view;
  std::vector<RenderStep> steps;
};

// A sweep of one axis (polar angle or a uniform) for the report's plots.
// The axes that move the camera rather than set a uniform: {"polar_deg"}.
const std::vector<std::string>& sweep_view_axes();
struct SweepSpec {
  std::string name, title, program, view, axis, metric = "rmse", compare = "image", y_label;
  std::vector<double> values;
  RenderStep truth;
  std::vector<RenderStep> series;
  nlohmann::json params = nlohmann::json::object();
};

// One technique of a [[bench]]: a reference render step and, optionally, one parameter swept
// over values (a define such as POM_LAYERS, a uniform, or the view's polar angle).
struct BenchTechnique {
  RenderStep step;
  std::string exercise;      // the exercise a submission's file replaces (bench --submission)
  std::string sweep_kind;    // "" (one point), "define", "uniform" or "polar_deg"
  std::string sweep_name;    // the define or uniform swept
  std::vector<double> values;
};

// Run time against error: every technique's points timed and compared with a ground truth.
struct BenchSpec {
  std::string name, title, program, view, metric = "flip_mean";
  nlohmann::json params = nlohmann::json::object();  // uniforms for the whole bench
  std::optional<std::array<int, 2>> resolution;
  int warmup = 2, repeats = 7;
  RenderStep truth;
  std::vector<BenchTechnique> techniques;
  int line = 0;
};

// One input of a [[stress]]: a uniform, a define or the view's polar angle set to values.
struct StressInput {
  std::string label, kind, name;     // kind: "uniform", "define" or "polar_deg"
  std::vector<double> values;
  nlohmann::json params = nlohmann::json::object();  // fixed uniforms while this input is swept
};

// Numerical stability of one exercise: a stress program writes the exercise's float result in
// (r, g) and the same formula evaluated in double precision in (b, a); over extreme inputs,
// NaN/Inf in (r, g), the error |float - double| and where it first breaks down.
struct StressSpec {
  std::string name, title, exercise, program;
  std::string explain;                       // what breaks where, and why (the report shows it)
  std::string view;                          // the camera (a fullscreen probe ignores it)
  nlohmann::json defines = nlohmann::json::object();
  nlohmann::json params = nlohmann::json::object();
  std::vector<StressInput> inputs;
  double bound = 1e-3;                       // breakdown: max |float - double| over this
  std::optional<double> finite_max;          // breakdown too: any |value| over this (unbounded output)
  std::optional<double> period;              // the values wrap (a frame position mod 32): circular error
  std::optional<std::array<int, 2>> resolution;
  int line = 0;
};

// The whole lab.
struct Lab {
  std::filesystem::path dir, toml_file;
  std::string name, title;
  // The language of every student-facing text loaded ([lab] lang, or --lang), and the languages
  // lab.toml's texts are written in ([lab] languages; lang first).
  Lang lang = Lang::en;
  std::vector<Lang> languages{Lang::en};
  // "file:line: 'key' in [table]" of each plain-string text in a lab of several languages (a
  // text shown in one language whatever --lang says); tests/lab_schema keeps the bundled labs' empty.
  std::vector<std::string> untranslated;
  std::array<int, 2> resolution{128, 128};
  glm::vec4 clear_color{0, 0, 0, 1};
  glm::vec3 light_position{1, 1.5f, 2}, light_color{1};
  nlohmann::json uniforms = nlohmann::json::object();
  std::map<std::string, MeshSpec> meshes;
  std::map<std::string, TextureSpec> textures;
  std::map<std::string, ViewSpec> views;
  std::optional<RandomViewSpec> random_views;
  std::vector<DrawSpec> draws;
  std::vector<ExerciseSpec> exercises;
  // Lab files of type declarations (structs) every exercise object starts with; no function
  // bodies (each object is linked with the others, a body would be defined twice).
  std::vector<std::filesystem::path> shared_declarations;
  std::vector<VariantSpec> variants;
  std::vector<MistakeSpec> mistakes;
  std::string hints = "diagnosis";   // what a failing check discloses: none | diagnosis | full
  std::vector<CheckSpec> checks;
  std::vector<ShowcaseSpec> showcases;
  std::vector<SweepSpec> sweeps;
  std::vector<BenchSpec> benches;
  std::vector<StressSpec> stresses;
  // Program → the value uniforms its glue declares (its draws' shaders, the lab files they
  // include, the shared declarations); samplers and the uniforms the harness sets are left out.
  std::map<std::string, std::set<std::string>> glue_uniforms;

  const ExerciseSpec* find_exercise(const std::string& name) const;
  const VariantSpec* find_variant(const std::string& name) const;
};

// Parses and validates `lab_dir`/lab.toml. Throws InputError with file, line and key for
// syntax errors, unknown keys, wrong types, references to undefined meshes/views/exercises, and
// uniform names that nothing declares.
// Texts ([lab] title, exercise titles, hints, ...) are loaded in `lang`, else the lab's [lab] lang.
Lab load_lab(const std::filesystem::path& lab_dir, std::optional<Lang> lang = std::nullopt);

// The uniforms a check, view, step, sweep or `--set` may give a value to in `program` (empty: in
// any program): [uniforms], what the glue declares, and u_time; sorted.
std::vector<std::string> settable_uniforms(const Lab& lab, const std::string& program = {});
// Throws InputError (exit 2) when `name` is not settable there, naming `origin` (e.g. "--set"),
// the nearest valid name and the fix.
void check_uniform_name(const Lab& lab, const std::string& name, const std::string& program,
                        const std::string& origin);
// Labs under `labs_dir`, sorted by name (folders holding a lab.toml).
std::vector<std::string> list_labs(const std::filesystem::path& labs_dir);

}  // namespace shadelab
