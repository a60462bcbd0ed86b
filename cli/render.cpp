// `shadelab render`: one image of a lab program, from a submission or the reference.
#include <fmt/format.h>

#include <cmath>

#include "shadelab/error.hpp"
#include "shadelab/image.hpp"
#include "shadelab/text.hpp"
#include "shadelab/util.hpp"
#include "shadelab/views.hpp"
#include "options.hpp"
#include "verbs.hpp"

namespace shadelab::cli {

namespace fs = std::filesystem;

namespace {

// "name=value" with value a number, true/false, or a comma-separated vector.
std::pair<std::string, nlohmann::json> parse_assignment(const std::string& text, const char* flag) {
  auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("{} '{}' must look like NAME=VALUE (e.g. height_scale=0.08)", flag, text));
  std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  if (value == "true" || value == "false") return {name, value == "true"};
  nlohmann::json arr = nlohmann::json::array();
  std::size_t start = 0;
  while (start <= value.size()) {
    std::size_t comma = value.find(',', start);
    std::string part = value.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    try {
      std::size_t used = 0;
      double d = std::stod(part, &used);
      if (used != part.size()) throw std::invalid_argument(part);
      arr.push_back(d);
    } catch (const std::exception&) {
      throw InputError(fmt::format("{} '{}': '{}' is not a number", flag, text, part));
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (arr.size() == 1) return {name, arr[0]};
  return {name, arr};
}

struct RenderArgs {
  std::string lab, submission = "student", view, output, program, exercise = "all", root = ".", cache_dir;
  std::vector<std::string> sets, defines, variants;
  bool reference = false;
  std::vector<int> size;
  double timeout_s = 10.0;
  std::string backend = "osmesa";
};

}  // namespace

void add_render_verb(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "render one view of a lab to an image file");
  cmd->add_option("lab", a->lab, "lab name")->required()->check(lab_name_validator());
  cmd->add_option("-o,--output", a->output, "output image (.png sRGB 8-bit, .exr linear float)")->required();
  cmd->add_option("--submission", a->submission, "folder holding one folder per lab (default: student)");
  cmd->add_flag("--reference", a->reference, "render the reference instead of the submission");
  cmd->add_option("--view", a->view, "view name from lab.toml (default: the first check's first view)");
  cmd->add_option("--set", a->sets, "uniform override NAME=VALUE (repeatable)");
  cmd->add_option("--define", a->defines, "preprocessor define NAME=VALUE (repeatable; default: the first check's)");
  cmd->add_option("--variant", a->variants, "use a [[variants]] implementation (repeatable)");
  cmd->add_option("--program", a->program, "program (draw group) to render (default: the first check's)");
  cmd->add_option("--exercise", a->exercise, "exercise taken from the submission (default all)");
  cmd->add_option("--size", a->size, "width height, 1 to 4096 each")->expected(2)->check(size_validator());
  cmd->add_option("--root", a->root, "repository root (default .)");
  cmd->add_option("--cache", a->cache_dir, "cache folder (default ROOT/.shadelab-cache)");
  cmd->add_option("--timeout", a->timeout_s, "wall-clock limit in seconds (default 10)")->check(seconds_validator());
  add_backend_option(cmd, a->backend);
  cmd->callback([a, &exit_code] {
    fs::path root = fs::absolute(a->root).lexically_normal();
    check_outputs({{"-o", a->output}}, {a->reference ? fs::path() : fs::path(a->submission), root / "labs", root / "reference"});
    Lab lab = load_lab(root / "labs" / a->lab);
    const CheckSpec* first = lab.checks.empty() ? nullptr : &lab.checks.front();
    std::string view_name = !a->view.empty() ? a->view : first && !first->views.empty() ? first->views.front() : "";
    if (view_name.empty() && !lab.views.empty()) view_name = lab.views.begin()->first;
    ViewInstance view = view_instance(lab, view_name);
    std::string program = !a->program.empty() ? a->program : first ? first->program : "main";
    if (!lab.glue_uniforms.count(program))
      throw InputError(fmt::format("lab {} has no program '{}' (no [[draws]] has program = \"{}\")", a->lab, program,
                                   program),
                       lab.toml_file);
    for (auto& s : a->sets) {
      auto [k, val] = parse_assignment(s, "--set");
      check_uniform_name(lab, k, program, fmt::format("--set {}", s));  // a typo would render the default
      view.uniforms[k] = val;
    }
    nlohmann::json defines = first && a->defines.empty() ? first->defines : nlohmann::json::object();
    for (auto& s : a->defines) {
      auto [k, val] = parse_assignment(s, "--define");
      defines[k] = val;
    }
    std::array<int, 2> res = a->size.size() == 2 ? std::array<int, 2>{a->size[0], a->size[1]} : lab.resolution;
    fs::path submission_dir = fs::absolute(fs::path(a->submission) / a->lab);
    if (!a->reference && !fs::is_directory(submission_dir))
      throw InputError("no such submission folder (pass --submission DIR holding one folder per lab, or --reference)",
                       submission_dir);
    RenderJob job = make_render_job(lab, root / "reference" / a->lab, submission_dir, program, defines, view,
                                    a->reference ? "" : a->exercise, a->variants, res);
    WorkerOptions wo;
    wo.root = root;
    wo.cache_dir = cache_folder(root, a->cache_dir);
    wo.display_base = fs::current_path();
    wo.timeout_s = a->timeout_s;
    wo.backend = a->backend;
    RenderWorker worker(wo);
    RenderResult r = worker.render(job);
    if (r.outcome != RenderOutcome::ok) {
      fmt::print(stderr, "{}: {}\n", to_string(r.outcome), printable(r.message));
      for (auto& d : r.diagnostics) fmt::print(stderr, "{}\n", printable(d.format()));
      // The reference is the instructor's input: its compile error is bad input too.
      bool bad_input = r.outcome == RenderOutcome::input_error ||
                       (a->reference && r.outcome == RenderOutcome::compile_error);
      exit_code = bad_input ? 2 : 1;
      return;
    }
    fs::path out(a->output);
    bool exr = out.extension() == ".exr";
    write_image(out, exr ? r.image : encode_srgb8(r.image));
    // NaN and Inf of the float render, counted before any encoding clamps them away.
    long nan_count = 0, inf_count = 0;
    for (float v : r.image.pixels) nan_count += std::isnan(v), inf_count += std::isinf(v);
    fmt::print("wrote {} ({}x{}, {} in {:.1f} ms: compile {:.1f}, textures {:.1f}, draw {:.1f}; {} NaN, {} Inf)\n",
               out.string(), res[0], res[1], a->reference ? "reference" : "submission", r.stats.value("total_ms", 0.0),
               r.stats.value("compile_ms", 0.0), r.stats.value("textures_ms", 0.0), r.stats.value("draw_ms", 0.0),
               nan_count, inf_count);
    exit_code = 0;
  });
}

}  // namespace shadelab::cli
