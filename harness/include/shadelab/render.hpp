// Render jobs and results as plain data, and the worker process that renders them with a
// wall-clock and memory limit (RenderWorker). GL-free: the renderer itself is renderer.hpp.
#pragma once
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "shadelab/image.hpp"
#include "shadelab/shader_source.hpp"

namespace shadelab {

// A diagnostic as JSON ({file, line, severity, message, source_line, excerpt{first_line, lines},
// instructor_code, text}) and back: the one form workers, grade results and the report share.
nlohmann::json diagnostic_to_json(const Diagnostic& diagnostic);
Diagnostic diagnostic_from_json(const nlohmann::json& json);

// A pinhole camera looking at `target`.
struct Camera {
  glm::vec3 eye{0, 0, 2}, target{0}, up{0, 1, 0};
  float fov_deg = 45.0f;
};

// The file compiled for one exercise of a render, and whose it is.
struct ExerciseFile {
  std::string path;           // the file
  std::string root;           // the folder it and what it includes must stay inside
  bool confidential = true;   // an instructor's file (reference, variant): never quoted in a message
};

// Everything one render needs; plain data so it can cross the process boundary as JSON.
struct RenderJob {
  std::string lab;                                   // folder name under <root>/labs
  std::string program = "main";
  std::map<std::string, ExerciseFile> exercise_files; // exercise file name → the file compiled for it
  nlohmann::json defines = nlohmann::json::object();
  Camera camera;
  glm::vec3 light_position{1, 1.5f, 2};
  nlohmann::json uniforms = nlohmann::json::object(); // every uniform value, final (make_render_job)
  int width = 128, height = 128;
  // Draw nothing: link what the program really calls and list those exercise files in
  // stats["exercises_called"] (what a file known to hang would cost this program).
  bool calls_only = false;
  // Timed frames after the image (bench): untimed warm-up frames, then timed ones whose wall
  // and GL times come back in stats["frame_ms"] / stats["gpu_ms"]. 0 repeats: none.
  int timing_warmup = 0, timing_repeats = 0;

  nlohmann::json to_json() const;
  static RenderJob from_json(const nlohmann::json& j);
};

// How a render ended. Only `ok` carries an image.
enum class RenderOutcome { ok, compile_error, input_error, timeout, crash, internal_error };
// "ok", "compile_error", ...
const char* to_string(RenderOutcome outcome);

// The image (linear RGBA32F, top row first) or what went wrong, and where the time went.
struct RenderResult {
  RenderOutcome outcome = RenderOutcome::internal_error;
  Image image;
  std::vector<Diagnostic> diagnostics;   // compile/link messages mapped to files
  std::string message;
  nlohmann::json stats = nlohmann::json::object();  // compile_ms, textures_ms, draw_ms, textures_generated, ...
};

// Limits and paths of a worker process.
struct WorkerOptions {
  std::filesystem::path executable;   // the shadelab binary (runs `shadelab __worker`); empty = /proc/self/exe
  std::filesystem::path root, cache_dir, display_base;
  double timeout_s = 10.0;
  std::size_t memory_mb = 4096;
  std::string role;                   // "reference" or "submission": messages, SHADELAB_WORKER_ROLE
  std::string backend = "osmesa";     // the worker's GL platform (offscreen_backends())
  // llvmpipe JIT-compiles every shader with LLVM; its optimisation passes cost more than they
  // save on the grader's small renders, so workers run without them (GALLIVM_PERF=nopt, the same
  // pixels: worker/worker.cpp says how that was measured) unless frames are timed (bench) or GALLIVM_PERF is set already.
  bool optimise_shader_code = false;
};

// Renders in a child process that is started once and reused; a render that exceeds the time
// limit or kills the process yields `timeout` / `crash`, and the next render starts a new child.
class RenderWorker {
public:
  explicit RenderWorker(WorkerOptions options);
  ~RenderWorker();
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;
  RenderResult render(const RenderJob& job);
  // Starts the process now without waiting for it to be ready, so its start-up overlaps with
  // the caller's work. Otherwise the first render starts it.
  void prestart();
  // Worker processes started so far (1 + restarts after timeouts and crashes).
  int starts() const { return starts_; }
  // Wall time spent starting worker processes (exec, dynamic linking, GL context), in ms.
  double start_ms() const { return start_ms_; }
  // {backend, gl_renderer, gl_version} as the worker's GL context reports them (waits for a started
  // worker to be ready, starts one if none ran); empty when no worker could start.
  nlohmann::json gl_info();
  // The same, for cache keys: without starting a worker when one of this backend already reported
  // on this host into this cache folder (cache/gl/<backend>-<host>.json, rewritten at every start),
  // so a grade whose renders are all cached starts none. A driver upgraded since the last start is
  // seen at the next grade that renders anything.
  nlohmann::json gl_info_for_keys();
  // What a study's JSON says it ran on: {shadelab_version, backend, gl_renderer, gl_version,
  // gallivm_perf (empty: LLVM's passes on), date}; `backend` when no worker could start.
  nlohmann::json run_record(const std::string& backend);

private:
  void start();
  void await_ready();
  void stop();
  std::filesystem::path gl_record_path() const;
  WorkerOptions options_;
  int pid_ = -1, to_child_ = -1, from_child_ = -1;
  int starts_ = 0;
  double start_ms_ = 0.0;
  bool awaiting_ready_ = false;
  std::chrono::steady_clock::time_point start_time_;
  nlohmann::json gl_info_ = nlohmann::json::object();
  // One render at a time: a grade's prefetch thread and its checks share the submission worker.
  std::recursive_mutex mutex_;
};

}  // namespace shadelab
