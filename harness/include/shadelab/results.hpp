// The grade result, typed: what `grade` makes and every consumer (the table, the exports, the
// report, the bench) reads. JSON only at the edges, through to_json / from_json: the schema
// "shadelab.grade/2" (README, "The grade JSON").
#pragma once
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/shader_source.hpp"
#include "shadelab/messages.hpp"

namespace shadelab {

inline constexpr const char* kGradeSchema = "shadelab.grade/2";

// piglit-style ordered status scale; `skip` sorts apart (it never makes a check worse).
enum class Status { pass, warn, fail, timeout, crash, skip };
// "pass", "warn", ... as written in JSON, the table and the exports: the one spelling.
const char* to_string(Status status);
// The status as a student reads it in `lang` (the grade table, the report); English is to_string's.
std::string status_text(Status status, Lang lang);
// The status named `text`; throws InputError for any other text.
Status status_from_string(const std::string& text);
// The worse of two statuses (pass < warn < fail < timeout < crash; skip is neutral).
Status worse(Status a, Status b);
// pass and warn earn a view's points; the other statuses do not.
inline bool passes(Status s) { return s == Status::pass || s == Status::warn; }

// Where render time went: per check (its cost) and per lab (the sum), reference and submission.
struct RenderStats {
  double wall_ms = 0;            // the check's (or lab's) wall time
  int renders = 0;               // worker renders (a cached reference render is none)
  int textures_generated = 0;    // textures are generated once per worker, by the first check sampling them
  int reference_cache_hits = 0;  // reference renders served from the disk cache
  int reference_retries = 0;     // reference renders run again after a worker died under them
  int submission_cache_hits = 0; // submission renders served from the disk cache (same files, job, renderer)
  int not_attempted = 0;         // checks skipped unrendered: every file they grade is the untouched template
  double render_wall_ms = 0, compile_ms = 0, draw_ms = 0, textures_ms = 0, metrics_ms = 0;
  RenderStats& operator+=(const RenderStats& other);
  RenderStats operator-(const RenderStats& other) const;  // what happened between two snapshots
};

// One diagnostic of a check and, when it is located in the submission, its file relative to
// the submission folder ("parallax/normal_map.glsl"), which reads the same wherever it ran.
struct CheckDiagnostic {
  Diagnostic diagnostic;
  std::string submission_path;
  // The diagnostic's text with its file relative to the submission folder when it lies there.
  std::string display_text() const;
};

struct ViewImages {
  std::string submission, reference, heatmap;  // relative to the grade's image folder
};

// One view of a check. metrics: name (the metric registry's) -> value; +inf (PSNR of equal
// images) is null in JSON.
struct ViewResult {
  std::string name;
  Status status = Status::pass;
  std::string message;
  std::map<std::string, double> metrics;
  std::optional<ViewImages> images;  // when the grade wrote images
};

// The known mistake a failing check looks like ([[mistakes]] in lab.toml), and what finding it cost.
struct CheckDiagnosis {
  std::string mistake, exercise, text;  // empty mistake: compared, none matched
  int compared = 0;                     // view comparisons with mistakes' renders
  double ms = 0;                        // wall time of the diagnosis (mistake renders, cached, and metrics)
};

struct CheckResult {
  std::string name, exercise;
  Status status = Status::pass;
  double points = 0, max_points = 0;
  bool bonus = false;
  std::string message;
  std::vector<CheckDiagnostic> diagnostics;
  std::vector<ViewResult> views;
  RenderStats stats;  // all zero for a check refused before rendering
  std::optional<CheckDiagnosis> diagnosis;  // a failing check compared with the known mistakes
  std::string accepted_variant;             // passes against this accepted [[variants]] entry, not the reference
  std::vector<std::string> uniforms_read;   // value uniforms the submission's renders set (blind-spot test)
};

struct ShowcaseStep {
  std::string label, image;  // image relative to the grade's image folder; "" = not written
};
// A technique's progression: one reference render per step.
struct ShowcaseResult {
  std::string name, title, view;
  std::vector<ShowcaseStep> steps;
};

struct SweepSeries {
  std::string name;
  std::vector<double> x, y;
};
// A metric against the ground truth along one axis, one series per implementation.
struct SweepResult {
  std::string name, title, x_label, y_label;
  std::vector<SweepSeries> series;
};

struct LabResult {
  std::string lab, title;
  Lang lang = Lang::en;   // of its title and messages; not in the JSON (machine output has no language)
  double score = 0, max_score = 0;
  std::vector<CheckResult> checks;
  std::vector<ShowcaseResult> showcases;
  std::vector<SweepResult> sweeps;
  RenderStats stats;
};

struct GradeStats {
  double wall_ms = 0;
  int reference_worker_starts = 0, submission_worker_starts = 0;
  double reference_worker_start_ms = 0, submission_worker_start_ms = 0;
  int second_submission_worker_starts = 0;  // the worker that renders ahead beside the first
  double second_submission_worker_start_ms = 0;
};

// How a result was made: enough to tell two runs apart, or to redo one.
struct RunInfo {
  std::string shadelab_version, backend, gl_renderer, gl_version, date;  // date: UTC, ISO 8601
  std::uint64_t seed = 1;
  std::string root, inputs;  // the repository root, and the fingerprint of submission + labs/ + reference/
  std::vector<std::string> labs, checks, exercises;  // the labs graded, the --check / --exercise globs
  double timeout_s = 0, budget_s = 0;                // budget 0 = none (null in JSON)
  std::size_t memory_mb = 0;
  bool showcases = false, sweeps = false;
};

struct GradeResult {
  std::string schema = kGradeSchema;
  std::string submission;  // absolute
  std::uint64_t seed = 1;
  double score = 0, max_score = 0;
  std::vector<LabResult> labs;
  GradeStats stats;
  RunInfo run;
  std::string image_dir;  // optional: where the images are, relative to the JSON file's folder
};

// JSON at the edges. from_json throws InputError naming what is missing or of the wrong type;
// a result of another schema is refused with the fix (grade again).
void to_json(nlohmann::json& j, const RenderStats& v);
void from_json(const nlohmann::json& j, RenderStats& v);
void to_json(nlohmann::json& j, const CheckDiagnostic& v);
void from_json(const nlohmann::json& j, CheckDiagnostic& v);
void to_json(nlohmann::json& j, const ViewResult& v);
void from_json(const nlohmann::json& j, ViewResult& v);
void to_json(nlohmann::json& j, const CheckResult& v);
void from_json(const nlohmann::json& j, CheckResult& v);
void to_json(nlohmann::json& j, const ShowcaseResult& v);
void from_json(const nlohmann::json& j, ShowcaseResult& v);
void to_json(nlohmann::json& j, const SweepResult& v);
void from_json(const nlohmann::json& j, SweepResult& v);
void to_json(nlohmann::json& j, const LabResult& v);
void from_json(const nlohmann::json& j, LabResult& v);
void to_json(nlohmann::json& j, const GradeResult& v);
void from_json(const nlohmann::json& j, GradeResult& v);

// A metric value as JSON: +inf and NaN are null (JSON has neither), counts are integers.
nlohmann::json metric_to_json(double value);
// null reads back as +inf (the only non-finite value a grade writes: PSNR of equal images).
double metric_from_json(const nlohmann::json& value);

}  // namespace shadelab
