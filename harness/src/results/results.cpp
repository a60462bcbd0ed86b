// The grade result's JSON form. Writing is total; reading checks every key it needs and says
// which one is missing or of the wrong type, so a hand-edited or foreign file is bad input.
#include "shadelab/results.hpp"

#include <fmt/format.h>

#include <cmath>

#include "shadelab/error.hpp"
#include "shadelab/render.hpp"

namespace shadelab {
using nlohmann::json;

namespace {

// Reads `key` of `j` into `out`; absent keys keep their default unless `required`.
template <class T>
void get(const json& j, const char* key, T& out, bool required = true) {
  if (!j.is_object())
    throw InputError(fmt::format("grade JSON: expected an object holding '{}', got {}", key, j.type_name()));
  auto it = j.find(key);
  if (it == j.end() || it->is_null()) {
    if (required) throw InputError(fmt::format("grade JSON: '{}' is missing in {}", key, j.dump().substr(0, 120)));
    return;
  }
  try {
    out = it->get<T>();
  } catch (const json::exception& e) {
    throw InputError(fmt::format("grade JSON: '{}' has the wrong type ({}): {}", key, it->type_name(), e.what()));
  }
}

}  // namespace

const char* to_string(Status s) {
  switch (s) {
    case Status::pass: return "pass";
    case Status::warn: return "warn";
    case Status::fail: return "fail";
    case Status::timeout: return "timeout";
    case Status::crash: return "crash";
    case Status::skip: return "skip";
  }
  return "?";
}

std::string status_text(Status s, Lang lang) {
  switch (s) {
    case Status::pass: return tr(lang, Msg::status_pass);
    case Status::warn: return tr(lang, Msg::status_warn);
    case Status::fail: return tr(lang, Msg::status_fail);
    case Status::timeout: return tr(lang, Msg::status_timeout);
    case Status::crash: return tr(lang, Msg::status_crash);
    case Status::skip: return tr(lang, Msg::status_skip);
  }
  return "?";
}

Status status_from_string(const std::string& text) {
  for (Status s : {Status::pass, Status::warn, Status::fail, Status::timeout, Status::crash, Status::skip})
    if (text == to_string(s)) return s;
  throw InputError(fmt::format("grade JSON: '{}' is not a status (pass, warn, fail, timeout, crash, skip)", text));
}

Status worse(Status a, Status b) {
  if (a == Status::skip) return b;
  if (b == Status::skip) return a;
  return int(a) > int(b) ? a : b;
}

RenderStats& RenderStats::operator+=(const RenderStats& o) {
  wall_ms += o.wall_ms;
  renders += o.renders;
  textures_generated += o.textures_generated;
  reference_cache_hits += o.reference_cache_hits;
  reference_retries += o.reference_retries;
  submission_cache_hits += o.submission_cache_hits;
  not_attempted += o.not_attempted;
  render_wall_ms += o.render_wall_ms;
  compile_ms += o.compile_ms;
  draw_ms += o.draw_ms;
  textures_ms += o.textures_ms;
  metrics_ms += o.metrics_ms;
  return *this;
}

RenderStats RenderStats::operator-(const RenderStats& o) const {
  RenderStats d = *this;
  d.wall_ms -= o.wall_ms;
  d.renders -= o.renders;
  d.textures_generated -= o.textures_generated;
  d.reference_cache_hits -= o.reference_cache_hits;
  d.reference_retries -= o.reference_retries;
  d.submission_cache_hits -= o.submission_cache_hits;
  d.not_attempted -= o.not_attempted;
  d.render_wall_ms -= o.render_wall_ms;
  d.compile_ms -= o.compile_ms;
  d.draw_ms -= o.draw_ms;
  d.textures_ms -= o.textures_ms;
  d.metrics_ms -= o.metrics_ms;
  return d;
}

std::string CheckDiagnostic::display_text() const {
  std::string text = diagnostic.format();
  const std::string& file = diagnostic.file;
  if (!submission_path.empty() && !file.empty() && text.rfind(file + ":", 0) == 0)
    text = submission_path + text.substr(file.size());
  return text;
}

json metric_to_json(double value) {
  if (!std::isfinite(value)) return nullptr;
  if (value == std::floor(value) && std::abs(value) < 1e15) return static_cast<long long>(value);
  return value;
}

double metric_from_json(const json& value) {
  if (value.is_null()) return INFINITY;
  if (!value.is_number())
    throw InputError(fmt::format("grade JSON: a metric must be a number or null, not {}", value.dump()));
  return value.get<double>();
}

void to_json(json& j, const RenderStats& v) {
  j = {{"wall_ms", v.wall_ms},
       {"renders", v.renders},
       {"textures_generated", v.textures_generated},
       {"reference_cache_hits", v.reference_cache_hits},
       {"reference_retries", v.reference_retries},
       {"submission_cache_hits", v.submission_cache_hits},
       {"not_attempted", v.not_attempted},
       {"render_wall_ms", v.render_wall_ms},
       {"compile_ms", v.compile_ms},
       {"draw_ms", v.draw_ms},
       {"textures_ms", v.textures_ms},
       {"metrics_ms", v.metrics_ms}};
}

void from_json(const json& j, RenderStats& v) {
  v = {};
  get(j, "wall_ms", v.wall_ms, false);
  get(j, "renders", v.renders, false);
  get(j, "textures_generated", v.textures_generated, false);
  get(j, "reference_cache_hits", v.reference_cache_hits, false);
  get(j, "reference_retries", v.reference_retries, false);
  get(j, "submission_cache_hits", v.submission_cache_hits, false);
  get(j, "not_attempted", v.not_attempted, false);
  get(j, "render_wall_ms", v.render_wall_ms, false);
  get(j, "compile_ms", v.compile_ms, false);
  get(j, "draw_ms", v.draw_ms, false);
  get(j, "textures_ms", v.textures_ms, false);
  get(j, "metrics_ms", v.metrics_ms, false);
}

void to_json(json& j, const CheckDiagnostic& v) {
  j = diagnostic_to_json(v.diagnostic);
  if (!v.submission_path.empty()) j["submission_path"] = v.submission_path;
}

void from_json(const json& j, CheckDiagnostic& v) {
  if (!j.is_object()) throw InputError("grade JSON: a diagnostic must be an object");
  v.diagnostic = diagnostic_from_json(j);
  v.submission_path = j.value("submission_path", "");
}

void to_json(json& j, const ViewResult& v) {
  json metrics = json::object();
  for (auto& [name, value] : v.metrics) metrics[name] = metric_to_json(value);
  j = {{"name", v.name}, {"status", to_string(v.status)}, {"message", v.message}, {"metrics", metrics}};
  if (v.images)
    j["images"] = {
        {"submission", v.images->submission}, {"reference", v.images->reference}, {"heatmap", v.images->heatmap}};
}

void from_json(const json& j, ViewResult& v) {
  v = {};
  get(j, "name", v.name);
  std::string status;
  get(j, "status", status);
  v.status = status_from_string(status);
  get(j, "message", v.message, false);
  if (auto it = j.find("metrics"); it != j.end() && it->is_object())
    for (auto& [name, value] : it->items()) v.metrics[name] = metric_from_json(value);
  if (auto it = j.find("images"); it != j.end() && it->is_object()) {
    ViewImages images;
    get(*it, "submission", images.submission, false);
    get(*it, "reference", images.reference, false);
    get(*it, "heatmap", images.heatmap, false);
    v.images = images;
  }
}

void to_json(json& j, const CheckResult& v) {
  j = {{"name", v.name},       {"exercise", v.exercise},       {"status", to_string(v.status)},
       {"points", v.points},   {"max_points", v.max_points},   {"bonus", v.bonus},
       {"message", v.message}, {"diagnostics", v.diagnostics}, {"views", v.views},
       {"stats", v.stats}};
  // "diagnosis" only when a mistake was named (what a student sees); the cost in stats.
  if (v.diagnosis && !v.diagnosis->mistake.empty())
    j["diagnosis"] = {{"mistake", v.diagnosis->mistake}, {"exercise", v.diagnosis->exercise}, {"text", v.diagnosis->text}};
  if (v.diagnosis) {
    j["stats"]["diagnosis_ms"] = v.diagnosis->ms;
    j["stats"]["diagnosis_compared"] = v.diagnosis->compared;
  }
  if (!v.accepted_variant.empty()) j["accepted_variant"] = v.accepted_variant;
  if (!v.uniforms_read.empty()) j["uniforms_read"] = v.uniforms_read;
}

void from_json(const json& j, CheckResult& v) {
  v = {};
  get(j, "name", v.name);
  get(j, "exercise", v.exercise, false);
  std::string status;
  get(j, "status", status);
  v.status = status_from_string(status);
  get(j, "points", v.points);
  get(j, "max_points", v.max_points);
  get(j, "bonus", v.bonus, false);
  get(j, "message", v.message, false);
  get(j, "diagnostics", v.diagnostics, false);
  get(j, "views", v.views, false);
  get(j, "stats", v.stats, false);
  if (auto it = j.find("diagnosis"); it != j.end() && it->is_object()) {
    CheckDiagnosis d;
    get(*it, "mistake", d.mistake);
    get(*it, "exercise", d.exercise, false);
    get(*it, "text", d.text, false);
    v.diagnosis = d;
  }
  get(j, "accepted_variant", v.accepted_variant, false);
  get(j, "uniforms_read", v.uniforms_read, false);
}

void to_json(json& j, const ShowcaseResult& v) {
  json steps = json::array();
  for (auto& s : v.steps) steps.push_back({{"label", s.label}, {"image", s.image}});
  j = {{"name", v.name}, {"title", v.title}, {"view", v.view}, {"steps", steps}};
}

void from_json(const json& j, ShowcaseResult& v) {
  v = {};
  get(j, "name", v.name);
  get(j, "title", v.title, false);
  get(j, "view", v.view, false);
  if (auto it = j.find("steps"); it != j.end() && it->is_array())
    for (auto& s : *it) {
      ShowcaseStep step;
      get(s, "label", step.label, false);
      get(s, "image", step.image, false);
      v.steps.push_back(step);
    }
}

void to_json(json& j, const SweepResult& v) {
  json series = json::array();
  for (auto& s : v.series) series.push_back({{"name", s.name}, {"x", s.x}, {"y", s.y}});
  j = {{"name", v.name}, {"title", v.title}, {"x_label", v.x_label}, {"y_label", v.y_label}, {"series", series}};
}

void from_json(const json& j, SweepResult& v) {
  v = {};
  get(j, "name", v.name);
  get(j, "title", v.title, false);
  get(j, "x_label", v.x_label, false);
  get(j, "y_label", v.y_label, false);
  if (auto it = j.find("series"); it != j.end() && it->is_array())
    for (auto& s : *it) {
      SweepSeries series;
      get(s, "name", series.name, false);
      get(s, "x", series.x, false);
      get(s, "y", series.y, false);
      v.series.push_back(series);
    }
}

void to_json(json& j, const LabResult& v) {
  j = {{"lab", v.lab},       {"title", v.title},         {"score", v.score},   {"max_score", v.max_score},
       {"checks", v.checks}, {"showcases", v.showcases}, {"sweeps", v.sweeps}, {"stats", v.stats}};
}

void from_json(const json& j, LabResult& v) {
  v = {};
  get(j, "lab", v.lab);
  get(j, "title", v.title, false);
  get(j, "score", v.score);
  get(j, "max_score", v.max_score);
  get(j, "checks", v.checks, false);
  get(j, "showcases", v.showcases, false);
  get(j, "sweeps", v.sweeps, false);
  get(j, "stats", v.stats, false);
}

void to_json(json& j, const GradeResult& v) {
  const RunInfo& r = v.run;
  j = {{"schema", v.schema},
       {"submission", v.submission},
       {"seed", v.seed},
       {"score", v.score},
       {"max_score", v.max_score},
       {"labs", v.labs},
       {"stats",
        {{"wall_ms", v.stats.wall_ms},
         {"reference_worker_starts", v.stats.reference_worker_starts},
         {"submission_worker_starts", v.stats.submission_worker_starts},
         {"reference_worker_start_ms", v.stats.reference_worker_start_ms},
         {"submission_worker_start_ms", v.stats.submission_worker_start_ms},
         {"second_submission_worker_starts", v.stats.second_submission_worker_starts},
         {"second_submission_worker_start_ms", v.stats.second_submission_worker_start_ms}}},
       {"run",
        {{"shadelab_version", r.shadelab_version},
         {"backend", r.backend},
         {"gl_renderer", r.gl_renderer},
         {"gl_version", r.gl_version},
         {"date", r.date},
         {"seed", r.seed},
         {"root", r.root},
         {"inputs", r.inputs},
         {"options",
          {{"labs", r.labs},
           {"seed", r.seed},
           {"timeout_s", r.timeout_s},
           {"memory_mb", r.memory_mb},
           {"backend", r.backend},
           {"budget_s", r.budget_s > 0 ? json(r.budget_s) : json()},
           {"checks", r.checks},
           {"exercises", r.exercises},
           {"showcases", r.showcases},
           {"sweeps", r.sweeps}}}}}};
  if (!v.image_dir.empty()) j["image_dir"] = v.image_dir;
}

void from_json(const json& j, GradeResult& v) {
  v = {};
  if (!j.is_object() || !j.contains("labs"))
    throw InputError(fmt::format("not a shadelab grade result (no \"labs\" key; expected schema {})", kGradeSchema));
  get(j, "schema", v.schema, false);
  if (v.schema != kGradeSchema)
    throw InputError(
        fmt::format("this grade result has schema '{}', this shadelab reads {}: run `shadelab grade "
                    "--json` again with this version",
                    v.schema, kGradeSchema));
  get(j, "submission", v.submission, false);
  get(j, "seed", v.seed, false);
  get(j, "score", v.score);
  get(j, "max_score", v.max_score);
  get(j, "labs", v.labs);
  get(j, "image_dir", v.image_dir, false);
  if (auto it = j.find("stats"); it != j.end() && it->is_object()) {
    get(*it, "wall_ms", v.stats.wall_ms, false);
    get(*it, "reference_worker_starts", v.stats.reference_worker_starts, false);
    get(*it, "submission_worker_starts", v.stats.submission_worker_starts, false);
    get(*it, "reference_worker_start_ms", v.stats.reference_worker_start_ms, false);
    get(*it, "submission_worker_start_ms", v.stats.submission_worker_start_ms, false);
    get(*it, "second_submission_worker_starts", v.stats.second_submission_worker_starts, false);
    get(*it, "second_submission_worker_start_ms", v.stats.second_submission_worker_start_ms, false);
  }
  if (auto it = j.find("run"); it != j.end() && it->is_object()) {
    RunInfo& r = v.run;
    get(*it, "shadelab_version", r.shadelab_version, false);
    get(*it, "backend", r.backend, false);
    get(*it, "gl_renderer", r.gl_renderer, false);
    get(*it, "gl_version", r.gl_version, false);
    get(*it, "date", r.date, false);
    get(*it, "seed", r.seed, false);
    get(*it, "root", r.root, false);
    get(*it, "inputs", r.inputs, false);
    if (auto o = it->find("options"); o != it->end() && o->is_object()) {
      get(*o, "labs", r.labs, false);
      get(*o, "timeout_s", r.timeout_s, false);
      get(*o, "memory_mb", r.memory_mb, false);
      get(*o, "budget_s", r.budget_s, false);
      get(*o, "checks", r.checks, false);
      get(*o, "exercises", r.exercises, false);
      get(*o, "showcases", r.showcases, false);
      get(*o, "sweeps", r.sweeps, false);
    }
  }
}

}  // namespace shadelab
