#include "viewer/state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "shadelab/error.hpp"
#include "shadelab/grade.hpp"
#include "shadelab/messages.hpp"

namespace shadelab::viewer {
namespace fs = std::filesystem;

namespace {
std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

ViewerState::ViewerState(const Lab& lab, ViewerConfig config) : lab_(&lab), config_(std::move(config)) {
  auto it = lab.views.find(config_.view);
  if (it == lab.views.end()) throw InputError(fmt::format("the lab has no view '{}' for the viewer", config_.view), lab.toml_file);
  const ViewSpec& v = it->second;
  base_ = {v.eye, v.target, v.up, v.fov_deg};
  light_ = v.light.value_or(lab.light_position);
  defines_ = config_.defines;
  uniforms_ = v.params.is_object() ? v.params : nlohmann::json::object();
  for (auto& [k, val] : config_.uniforms.items()) uniforms_[k] = val;
  playing = config_.playing;
}

double ViewerState::uniform_number(const std::string& name) const {
  if (uniforms_.contains(name) && uniforms_[name].is_number()) return uniforms_[name].get<double>();
  if (lab_->uniforms.contains(name) && lab_->uniforms[name].is_number()) return lab_->uniforms[name].get<double>();
  return 0.0;
}

void ViewerState::set_uniform(const std::string& name, double value) {
  for (const Slider& s : config_.sliders)
    if (s.uniform == name) value = std::clamp(value, s.min, s.max);
  uniforms_[name] = value;
}

bool ViewerState::press(int code) {
  for (const KeyBinding& k : config_.keys) {
    if (k.code != code) continue;
    if (k.toggle && toggled_.count(code)) {
      // Second press: put back what the first one replaced.
      const nlohmann::json& saved = toggled_[code];
      for (auto& [name, value] : saved["defines"].items()) {
        if (value.is_null()) defines_.erase(name);
        else defines_[name] = value;
      }
      for (auto& [name, value] : saved["uniforms"].items()) {
        if (value.is_null()) uniforms_.erase(name);
        else uniforms_[name] = value;
      }
      variants_ = saved["variants"].get<std::vector<std::string>>();
      toggled_.erase(code);
      return true;
    }
    nlohmann::json saved = {{"defines", nlohmann::json::object()}, {"uniforms", nlohmann::json::object()},
                            {"variants", variants_}};
    for (auto& [name, value] : k.defines.items()) {
      saved["defines"][name] = defines_.contains(name) ? defines_[name] : nlohmann::json();
      defines_[name] = value;
    }
    for (auto& [name, value] : k.uniforms.items()) {
      saved["uniforms"][name] = uniforms_.contains(name) ? uniforms_[name] : nlohmann::json();
      uniforms_[name] = value;
    }
    for (auto& [name, step] : k.add.items()) set_uniform(name, uniform_number(name) + step.get<double>());
    // A key that picks a technique (defines) also picks its variants, none if it names none.
    if (!k.variants.empty() || !k.defines.empty()) variants_ = k.variants;
    if (k.toggle) toggled_[code] = saved;
    else toggled_.clear();  // another key's state replaces any toggle's
    return true;
  }
  return false;
}

void ViewerState::orbit(double az, double el) {
  azimuth_deg_ += az;
  elevation_deg_ = std::clamp(elevation_deg_ + el, -85.0, 85.0);
}
void ViewerState::zoom(double factor) { zoom_ = std::clamp(zoom_ * factor, 0.1, 10.0); }
void ViewerState::reset_camera() { azimuth_deg_ = elevation_deg_ = 0, zoom_ = 1; }

void ViewerState::advance(double seconds) {
  if (!playing || config_.time_uniform.empty()) return;
  set_uniform(config_.time_uniform, uniform_number(config_.time_uniform) + seconds);
}

Camera ViewerState::camera() const {
  // Untouched, the camera is the view's exactly (so a screenshot matches `render --view`).
  if (azimuth_deg_ == 0 && elevation_deg_ == 0 && zoom_ == 1) return base_;
  glm::vec3 up = glm::normalize(base_.up);
  glm::vec3 offset = base_.eye - base_.target;
  glm::vec3 right = glm::cross(offset, up);
  if (glm::length(right) < 1e-6f) right = glm::vec3(1, 0, 0);
  right = glm::normalize(right);
  glm::mat4 r = glm::rotate(glm::mat4(1), glm::radians(float(azimuth_deg_)), up);
  r = glm::rotate(r, glm::radians(float(elevation_deg_)), right);
  Camera c = base_;
  c.eye = base_.target + glm::vec3(r * glm::vec4(offset, 0)) * float(zoom_);
  return c;
}

RenderJob ViewerState::job(const fs::path& reference_dir, const std::vector<ExerciseSource>& sources,
                           bool reference_side, const fs::path& submission_dir) const {
  ViewInstance view{config_.view, 0, camera(), light_, uniforms_};
  RenderJob j = make_render_job(*lab_, reference_dir, submission_dir, config_.program, defines_, view, "", variants_,
                                config_.size);
  if (reference_side) return j;
  for (const ExerciseSource& s : sources)
    if (s.from_submission) {
      // A variant replaces its exercise's file on both sides: the key shows the variant.
      bool replaced_by_variant = false;
      for (auto& v : variants_)
        if (auto* spec = lab_->find_variant(v); spec && lab_->find_exercise(spec->exercise)->file == s.file)
          replaced_by_variant = true;
      if (!replaced_by_variant) j.exercise_files[s.file] = {(submission_dir / s.file).string(), submission_dir.string(), false};
    }
  return j;
}

std::string ViewerState::summary() const {
  std::string text;
  for (auto& [k, v] : defines_.items()) text += fmt::format("{}={} ", k, v.dump());
  std::vector<std::string> shown;
  for (const KeyBinding& k : config_.keys)
    for (auto& [name, step] : k.add.items())
      if (std::find(shown.begin(), shown.end(), name) == shown.end()) shown.push_back(name);
  for (auto& s : config_.sliders)
    if (std::find(shown.begin(), shown.end(), s.uniform) == shown.end()) shown.push_back(s.uniform);
  for (auto& name : shown) text += fmt::format("{}={:.4g} ", name, uniform_number(name));
  if (!config_.time_uniform.empty())
    text += fmt::format("{}={:.2f}{} ", config_.time_uniform, uniform_number(config_.time_uniform), playing ? tr(lab_->lang, Msg::viewer_playing) : "");
  for (auto& v : variants_) text += "variant " + v + " ";
  return text;
}

std::vector<ExerciseSource> exercise_sources(const Lab& lab, const fs::path& submission_dir, const fs::path& template_dir,
                                             bool reference_only) {
  std::vector<ExerciseSource> out;
  std::error_code ec;
  bool is_template_dir = fs::equivalent(submission_dir, template_dir, ec);
  for (const auto& e : lab.exercises) {
    ExerciseSource s{e.file, false, ""};
    fs::path mine = submission_dir / e.file, tmpl = template_dir / e.file;
    if (reference_only) s.why = tr(lab.lang, Msg::viewer_owner_reference_flag);
    else if (!fs::is_regular_file(mine)) s.why = tr(lab.lang, Msg::viewer_owner_missing);
    else if (!is_template_dir && fs::is_regular_file(tmpl) && read_text(mine) == read_text(tmpl))
      s.why = tr(lab.lang, Msg::viewer_owner_template);
    else s.from_submission = true, s.why = tr(lab.lang, Msg::viewer_owner_yours);
    out.push_back(s);
  }
  return out;
}

}  // namespace shadelab::viewer
