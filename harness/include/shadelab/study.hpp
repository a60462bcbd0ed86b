// Studies of the reference: what a technique looks like step by step (showcases) and how far
// each implementation strays from a ground truth along one axis, the view angle or a uniform
// (sweeps). The report plots them; the bench builds on them. Everything here renders the
// reference, through ReferenceRenders: trusted, deterministic, cached on disk by content.
#pragma once
#include <array>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/lab.hpp"
#include "shadelab/render.hpp"
#include "shadelab/results.hpp"
#include "shadelab/views.hpp"

namespace shadelab {

// Hash of the names and contents of every file under `folders` (links by where they point):
// what a cached result depends on.
std::string content_fingerprint(const std::vector<std::filesystem::path>& folders);

// RenderStats shared by two threads (the reference renders beside the submission).
class SharedRenderStats {
public:
  // Counts one worker render that took `wall_ms`, with the worker's own stats.
  void add_render(const RenderResult& result, double wall_ms);
  void add(const RenderStats& delta);
  RenderStats snapshot() const;

private:
  mutable std::mutex mutex_;
  RenderStats stats_;
};

// Renders `job` on `worker`, counting it in `stats`.
RenderResult timed_render(RenderWorker& worker, const RenderJob& job, SharedRenderStats& stats);

// A reference render that failed, as the exception it is: a reference exercise or glue shader
// that does not compile, or a lab.toml the renderer refuses, is bad input located at the file
// and line (exit 2); only a timeout, a crash or an internal error is the harness's (exit 3).
// `what` names the render ("lab parallax check normal_map view head_on").
[[noreturn]] void throw_reference_failure(const RenderResult& result, const std::string& what);

// The reference renders of one lab: served from `cache_dir`/renders when the lab folder, the
// reference folder, the texture generators and the job are unchanged; a worker that dies under
// a render is retried once on a fresh one (the reference is trusted: a death says nothing about it).
class ReferenceRenders {
public:
  ReferenceRenders(const Lab& lab, std::filesystem::path reference_dir, const std::filesystem::path& cache_dir,
                   RenderWorker& worker, SharedRenderStats& stats);
  ~ReferenceRenders();
  ReferenceRenders(const ReferenceRenders&) = delete;
  ReferenceRenders& operator=(const ReferenceRenders&) = delete;

  const Lab& lab() const { return lab_; }
  const std::filesystem::path& reference_dir() const { return reference_dir_; }
  // What every render of the lab depends on besides its job: lab, reference, texture generators.
  const std::string& fingerprint() const;
  // The job rendering the reference only (with `variants` in place of their exercises).
  RenderJob job(const std::string& program, const nlohmann::json& defines, const ViewInstance& view,
                const std::vector<std::string>& variants, std::array<int, 2> resolution) const;
  // The render, ok or not (a failed one is not cached).
  RenderResult render(const RenderJob& job);
  // The render, or throw_reference_failure(`what`).
  RenderResult render_or_throw(const RenderJob& job, const std::string& what);

private:
  struct Cache;
  const Lab& lab_;
  std::filesystem::path reference_dir_;
  std::unique_ptr<Cache> cache_;
  RenderWorker& worker_;
  SharedRenderStats& stats_;
};

// What a study verb (bench, stress) runs on: one lab, the reference's worker (trusted: a long
// time limit) and a submission's (the given limit), and the reference's cached renders. Neither
// worker starts before its first render. Members in construction order.
struct StudySessionOptions {
  std::filesystem::path root, cache_dir;  // cache_dir empty: root/.shadelab-cache
  std::string lab, backend = "osmesa";
  double reference_timeout_s = 60.0, submission_timeout_s = 10.0;
  bool optimise_shader_code = false;  // WorkerOptions::optimise_shader_code, both workers
};
struct StudySession {
  explicit StudySession(const StudySessionOptions& options);
  const std::filesystem::path cache_dir;
  const Lab lab;
  RenderWorker reference_worker, submission_worker;
  SharedRenderStats stats;
  ReferenceRenders reference;
};

// One showcase: each step rendered at the showcase's view; with `image_dir`, each step's sRGB
// image is written to <lab>/showcase/<name>_<i>.png under it.
ShowcaseResult run_showcase(ReferenceRenders& reference, const ShowcaseSpec& showcase,
                            const std::filesystem::path& image_dir = {});

// The view of `sweep` at one value of its axis ("polar_deg": the camera tilted from the random
// views' axis; otherwise the uniform `axis` set to `value`).
ViewInstance sweep_view(const Lab& lab, const SweepSpec& sweep, double value);
// The image a sweep compares: sRGB RGB (display metrics), or the raw floats for compare = "values".
Image sweep_image(const SweepSpec& sweep, const Image& linear);
// The sweep's metric between the truth's and a series' image (both from sweep_image).
double sweep_metric(const SweepSpec& sweep, const Image& truth, const Image& image);
// One sweep: the truth and every series rendered at every value, one metric per (series, value).
SweepResult run_sweep(ReferenceRenders& reference, const SweepSpec& sweep);

// ---- bench: run time against error -----------------------------------------------------------

// Median and spread of timed frames, in ms (samples 0: not measured).
struct TimeSummary {
  int samples = 0;
  double median = 0, p25 = 0, p75 = 0, min = 0, max = 0;
};
// The summary of `ms` (any order).
TimeSummary summarize_times(std::vector<double> ms);

// One bench point: a technique at one value of its swept parameter, timed and compared.
struct BenchPoint {
  std::string technique, source = "reference";  // source: "reference" or "submission"
  std::string sweep_kind, sweep_name;           // as in lab.toml (empty: a single point)
  double value = 0;                             // the swept parameter's value
  nlohmann::json defines = nlohmann::json::object();
  std::string outcome = "ok", message;          // a submission's render can fail
  TimeSummary frame_ms;                         // glFinish-bounded wall time per frame
  TimeSummary gpu_ms;                           // GL_TIME_ELAPSED per frame (samples 0: no timer query)
  double flip_mean = 0, rmse = 0, max_abs = 0;  // against the ground truth, on sRGB images
  long nan_count = 0, inf_count = 0;            // in the linear float render
  bool pareto = false;                          // no other point is both faster and more accurate
  double error(const std::string& metric) const;
};

// A submission's technique against the reference's series of the same technique.
struct BenchComparison {
  std::string technique;
  double submission_ms = 0, submission_error = 0;
  std::optional<double> reference_error_at_equal_time;  // interpolated (log-log) on the series
  std::optional<double> reference_ms_at_equal_error;    // absent: outside the series' range
};

struct BenchResult {
  std::string name, title, view, metric, truth_label;
  std::array<int, 2> resolution{0, 0};
  int warmup = 0, repeats = 0;
  std::vector<BenchPoint> points;
  std::vector<BenchComparison> comparisons;
};

// Marks the Pareto front of `points` on (frame_ms.median, error(metric)): ok points only.
void mark_pareto_front(std::vector<BenchPoint>& points, const std::string& metric);

// How a bench is run: overrides of the lab's numbers, and an optional submission to bench.
struct BenchOptions {
  std::optional<int> warmup, repeats;
  std::optional<std::array<int, 2>> resolution;
  std::filesystem::path submission_dir;       // <submission>/<lab>; empty: reference only
  RenderWorker* submission_worker = nullptr;  // runs the submission's renders (untrusted)
};

// Every technique of `bench` timed on `timing_worker` (the reference's, trusted), its error
// against the truth (served by `reference`'s cache), the Pareto front marked; with a
// submission, each technique naming an exercise is also rendered with the submission's file
// and compared with the reference's series at equal time and at equal error.
BenchResult run_bench(ReferenceRenders& reference, RenderWorker& timing_worker, const BenchSpec& bench,
                      const BenchOptions& options, SharedRenderStats& stats);

// "shadelab.bench/1": {schema, lab, submission, run, benches: [...]}; `run` is passed through.
nlohmann::json bench_to_json(const std::string& lab, const std::vector<BenchResult>& benches,
                             const nlohmann::json& run, const std::string& submission = {});
// One CSV row per point (header first): bench, technique, source, parameter, value, times, errors, pareto.
std::string bench_to_csv(const std::string& lab, const std::vector<BenchResult>& benches);
// The table printed by `shadelab bench` (front points marked '*').
std::string bench_table(const BenchResult& bench);

}  // namespace shadelab
