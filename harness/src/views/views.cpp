// View expansion and job building: the one place a lab view becomes a camera, a light, uniform
// values and a RenderJob.
#include "shadelab/views.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "shadelab/error.hpp"
#include "shadelab/util.hpp"

namespace shadelab {
namespace fs = std::filesystem;

namespace {

// Uniform in [0, 1) from a 64-bit generator, the same on every platform (std distributions are not).
double unit(std::mt19937_64& rng) { return double(rng() >> 11) * (1.0 / 9007199254740992.0); }

glm::vec3 pick_up(const glm::vec3& dir) {
  glm::vec3 up(0, 1, 0);
  if (std::abs(glm::dot(glm::normalize(dir), up)) > 0.98f) up = {0, 0, 1};
  return up;
}

std::string param_label(const nlohmann::json& params) {
  std::string out;
  for (auto& [k, v] : params.items()) out += fmt::format("{}{}={}", out.empty() ? "" : ",", k, v.dump());
  return out;
}

}  // namespace

ViewInstance view_instance(const Lab& lab, const std::string& name, const nlohmann::json& params) {
  auto it = lab.views.find(name);
  if (it == lab.views.end()) {
    std::string known;
    for (auto& [n, _] : lab.views) known += " " + n;
    throw InputError(fmt::format("lab {} has no view '{}' (views:{})", lab.name, name, known), lab.toml_file);
  }
  const ViewSpec& v = it->second;
  ViewInstance vi{name, v.line, {v.eye, v.target, v.up, v.fov_deg}, v.light.value_or(lab.light_position), v.params};
  for (auto& [k, x] : params.items()) vi.uniforms[k] = x;
  return vi;
}

ViewInstance stress_view(const Lab& lab, const StressSpec& s, const StressInput& in, double value) {
  ViewInstance view = view_instance(lab, s.view, s.params);
  for (auto& [k, v] : in.params.items()) view.uniforms[k] = v;
  if (in.kind == "uniform") view.uniforms[in.name] = value;
  else if (in.kind == "polar_deg")
    view = tilted(view, lab.random_views ? lab.random_views->axis : glm::vec3(0, 0, 1), float(value));
  return view;
}

std::vector<ViewInstance> stress_check_views(const Lab& lab, const CheckSpec& check) {
  auto s = std::find_if(lab.stresses.begin(), lab.stresses.end(), [&](const StressSpec& x) { return x.name == check.stress; });
  if (s == lab.stresses.end())
    throw InputError(fmt::format("check {} names no [[stress]] of lab {}", check.name, lab.name), lab.toml_file);
  std::vector<ViewInstance> out;
  for (const StressInput& in : s->inputs)
    for (double value : in.values) {
      ViewInstance view = stress_view(lab, *s, in, value);
      view.name = fmt::format("{} = {:g}", in.label, value);
      view.line = s->line;
      out.push_back(std::move(view));
    }
  return out;
}

std::vector<ViewInstance> expand_views(const Lab& lab, const CheckSpec& check, std::uint64_t seed) {
  if (check.compare == "stress") return stress_check_views(lab, check);
  std::vector<ViewInstance> base;
  for (auto& name : check.views) base.push_back(view_instance(lab, name));
  if (check.random_views > 0) {
    if (!lab.random_views)
      throw InputError(fmt::format("check {} asks for random views but the lab has no [random_views]", check.name),
                       lab.toml_file);
    const RandomViewSpec& r = *lab.random_views;
    std::mt19937_64 rng(fnv1a(fmt::format("{}/{}/{}", seed, lab.name, check.name)));
    glm::vec3 axis = glm::normalize(r.axis);
    glm::vec3 e1 = glm::normalize(glm::cross(axis, std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
    glm::vec3 e2 = glm::cross(axis, e1);
    const std::array<float, 2> polar_deg = check.random_polar_deg.value_or(r.polar_deg);
    const std::array<float, 2> azimuth_deg = check.random_azimuth_deg.value_or(r.azimuth_deg);
    for (int i = 0; i < check.random_views; ++i) {
      float polar = glm::radians(polar_deg[0] + float(unit(rng)) * (polar_deg[1] - polar_deg[0]));
      float az = glm::radians(azimuth_deg[0] + float(unit(rng)) * (azimuth_deg[1] - azimuth_deg[0]));
      float dist = r.distance[0] + float(unit(rng)) * (r.distance[1] - r.distance[0]);
      glm::vec3 dir = std::cos(polar) * axis + std::sin(polar) * (std::cos(az) * e1 + std::sin(az) * e2);
      ViewInstance vi;
      vi.name = fmt::format("random{}", i + 1);
      vi.line = r.line;
      vi.camera = {r.target + dist * dir, r.target, pick_up(dir), r.fov_deg};
      vi.light = lab.light_position;
      for (auto& [k, range] : r.param_ranges.items()) {
        double a = range[0].get<double>(), b = range[1].get<double>();
        vi.uniforms[k] = a + unit(rng) * (b - a);
      }
      for (const std::string& k : r.seed_uniforms)
        vi.uniforms[k] = double(1 + fnv1a(fmt::format("{}/{}/{}/{}/{}", seed, lab.name, check.name, i, k)) % 65535);
      base.push_back(vi);
    }
  }
  std::vector<ViewInstance> out;
  for (auto& vi : base)
    for (std::size_t p = 0; p < check.params.size(); ++p) {
      ViewInstance x = vi;
      for (auto& [k, v] : check.params[p].items()) x.uniforms[k] = v;
      if (check.params.size() > 1 && !check.params[p].empty()) x.name += "@" + param_label(check.params[p]);
      out.push_back(x);
    }
  return out;
}

ViewInstance tilted(ViewInstance view, const glm::vec3& axis_in, float polar_deg) {
  Camera& c = view.camera;
  glm::vec3 axis = glm::normalize(axis_in);
  glm::vec3 rel = c.eye - c.target;
  float d = glm::length(rel);
  glm::vec3 e1 = rel - glm::dot(rel, axis) * axis;
  if (glm::length(e1) < 1e-5f) e1 = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  e1 = glm::normalize(e1 - glm::dot(e1, axis) * axis);
  float p = glm::radians(polar_deg);
  c.eye = c.target + d * (std::cos(p) * axis + std::sin(p) * e1);
  if (glm::length(glm::cross(glm::normalize(c.target - c.eye), c.up)) < 1e-3f) c.up = pick_up(c.target - c.eye);
  return view;
}

RenderJob make_render_job(const Lab& lab, const fs::path& reference_dir, const fs::path& submission_dir,
                          const std::string& program, const nlohmann::json& defines, const ViewInstance& view,
                          const std::string& exercise_from_submission, const std::vector<std::string>& variants,
                          std::array<int, 2> resolution) {
  RenderJob job;
  job.lab = lab.name;
  job.program = program;
  job.defines = defines;
  job.camera = view.camera;
  job.light_position = view.light;
  // Every layer is merged here, once: the worker sets exactly these values.
  job.uniforms = lab.uniforms.is_object() ? lab.uniforms : nlohmann::json::object();
  for (auto& [k, v] : view.uniforms.items()) job.uniforms[k] = v;
  job.width = resolution[0];
  job.height = resolution[1];
  // Each exercise file is its own shader object, confined to its own folder: a submission's
  // file (and what it includes) must stay in the submission's lab folder, which is never the
  // reference, and an instructor's file is never quoted in a message.
  for (auto& e : lab.exercises) {
    const bool from_sub = exercise_from_submission == "all" || exercise_from_submission == e.name;
    const fs::path& dir = from_sub ? submission_dir : reference_dir;
    job.exercise_files[e.file] = {(dir / e.file).string(), dir.string(), !from_sub};
  }
  for (auto& vname : variants) {
    const VariantSpec* v = lab.find_variant(vname);
    if (!v) throw InputError(fmt::format("lab {} has no variant '{}'", lab.name, vname), lab.toml_file);
    job.exercise_files[lab.find_exercise(v->exercise)->file] = {v->file.string(), v->file.parent_path().string(), true};
  }
  return job;
}

}  // namespace shadelab
