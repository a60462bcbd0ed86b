// Isolation of untrusted shaders, the grader's side (GL-free): renders run in a child process
// (`shadelab __worker`, render/worker_main.cpp) that is started once per RenderWorker and reused, so a process start (~70 ms with LLVM loaded) is paid
// once per submission, not per render. A render past the time limit is killed (an endless loop
// in a fragment shader hangs glFinish for ever) and a dead child is a `crash` verdict.
// A worker never outlives its grader: it watches its job pipe and exits when the grader is gone.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <thread>

#include "shadelab/error.hpp"
#include "shadelab/lifecycle.hpp"
#include "shadelab/render.hpp"
#include "shadelab/util.hpp"
#include "worker/wire.hpp"

extern char** environ;

namespace shadelab {
namespace fs = std::filesystem;
using wire::Clock;
using wire::read_all;
using wire::send_message;
using wire::write_all;

const char* to_string(RenderOutcome o) {
  switch (o) {
    case RenderOutcome::ok: return "ok";
    case RenderOutcome::compile_error: return "compile_error";
    case RenderOutcome::input_error: return "input_error";
    case RenderOutcome::timeout: return "timeout";
    case RenderOutcome::crash: return "crash";
    case RenderOutcome::internal_error: return "internal_error";
  }
  return "?";
}

nlohmann::json diagnostic_to_json(const Diagnostic& d) {
  return {{"file", d.file},         {"line", d.line},
          {"severity", d.severity}, {"message", d.message},
          {"source_line", d.source_line},
          {"excerpt", {{"first_line", d.excerpt_first}, {"lines", d.excerpt}}},
          {"instructor_code", d.instructor_code},
          {"text", d.format()}};
}

Diagnostic diagnostic_from_json(const nlohmann::json& j) {
  Diagnostic d;
  d.file = j.value("file", "");
  d.line = j.value("line", 0);
  d.severity = j.value("severity", "");
  d.message = j.value("message", "");
  d.source_line = j.value("source_line", "");
  if (j.contains("excerpt") && j["excerpt"].is_object()) {
    d.excerpt_first = j["excerpt"].value("first_line", 0);
    d.excerpt = j["excerpt"].value("lines", std::vector<std::string>{});
  }
  d.instructor_code = j.value("instructor_code", false);
  return d;
}

nlohmann::json RenderJob::to_json() const {
  auto v3 = [](const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  nlohmann::json files = nlohmann::json::object();
  for (const auto& [name, f] : exercise_files)
    files[name] = {{"path", f.path}, {"root", f.root}, {"confidential", f.confidential}};
  nlohmann::json j = {{"lab", lab},
          {"program", program},
          {"exercise_files", files},
          {"defines", defines},
          {"camera", {{"eye", v3(camera.eye)}, {"target", v3(camera.target)}, {"up", v3(camera.up)}, {"fov", camera.fov_deg}}},
          {"light", v3(light_position)},
          {"uniforms", uniforms},
          {"width", width},
          {"height", height},
          {"calls_only", calls_only}};
  // Only timed jobs carry the timing keys: every other job (and its cache key) stays as it was.
  if (timing_repeats > 0) {
    j["timing_warmup"] = timing_warmup;
    j["timing_repeats"] = timing_repeats;
  }
  return j;
}

RenderJob RenderJob::from_json(const nlohmann::json& j) {
  auto v3 = [](const nlohmann::json& a) { return glm::vec3(a[0].get<float>(), a[1].get<float>(), a[2].get<float>()); };
  RenderJob job;
  job.lab = j.at("lab");
  job.program = j.at("program");
  for (const auto& [name, f] : j.at("exercise_files").items())
    job.exercise_files[name] = {f.at("path"), f.at("root"), f.at("confidential")};
  job.defines = j.at("defines");
  const auto& c = j.at("camera");
  job.camera = {v3(c.at("eye")), v3(c.at("target")), v3(c.at("up")), c.at("fov").get<float>()};
  job.light_position = v3(j.at("light"));
  job.uniforms = j.at("uniforms");
  job.width = j.at("width");
  job.height = j.at("height");
  job.calls_only = j.value("calls_only", false);
  job.timing_warmup = j.value("timing_warmup", 0);
  job.timing_repeats = j.value("timing_repeats", 0);
  return job;
}

RenderWorker::RenderWorker(WorkerOptions options) : options_(std::move(options)) {}
RenderWorker::~RenderWorker() { stop(); }

void RenderWorker::start() {
  int down[2], up[2];
  if (::pipe2(down, O_CLOEXEC) != 0 || ::pipe2(up, O_CLOEXEC) != 0)
    throw InternalError(fmt::format("cannot create pipes for the render worker: {}", std::strerror(errno)));
  // /proc/self/exe still runs this binary when a rebuild has replaced the file on disk.
  fs::path exe = options_.executable.empty() ? fs::path("/proc/self/exe") : options_.executable;
  std::string root = options_.root.string(), cache = options_.cache_dir.string(),
              base = options_.display_base.string(), exe_s = exe.string(), backend = options_.backend;
  rlim_t mem = rlim_t(options_.memory_mb) << 20;
  // The role goes in the environment, so `ps e` and the test hook can tell the workers apart.
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e)
    if (std::strncmp(*e, "SHADELAB_WORKER_ROLE=", 21) != 0) env.push_back(*e);
  if (!options_.role.empty()) env.push_back("SHADELAB_WORKER_ROLE=" + options_.role);
  // Without LLVM's optimisation passes llvmpipe compiles a program in about half the time and
  // runs it slower; a grade compiles far more than it draws (128 x 128 views), so it gains: a
  // one-exercise re-grade 0.716 -> 0.561 s, medians of 7 alternating runs (README). The passes keep IEEE results
  // (no fast-math): all 741 renders of the three labs' reference came out bit-identical, so a
  // cached render serves either way and the cache keys leave the flag out.
  if (!options_.optimise_shader_code && !std::getenv("GALLIVM_PERF")) env.push_back("GALLIVM_PERF=nopt");
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  // Exec afresh rather than run the worker in the forked copy: OpenImageIO's dependencies start
  // four threads when loaded, and a lock one of them holds at fork would stay held in the child.
  // The exec costs ~0.45 s of dynamic linking, which prestart() overlaps with the parent's work.
  start_time_ = Clock::now();
  pid_t pid = ::fork();
  if (pid < 0) throw InternalError(fmt::format("fork failed: {}", std::strerror(errno)));
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    // Move the pipe ends above 10 first: dup2 onto an fd that is already 3 or 4 would keep O_CLOEXEC.
    int in_fd = ::fcntl(down[0], F_DUPFD, 10), out_fd = ::fcntl(up[1], F_DUPFD, 10);
    ::dup2(in_fd, 3);
    ::dup2(out_fd, 4);
    rlimit lim{mem, mem};
    ::setrlimit(RLIMIT_AS, &lim);
    ::setpgid(0, 0);
    const char* argv[] = {exe_s.c_str(), "__worker", root.c_str(), cache.c_str(), base.c_str(), backend.c_str(), nullptr};
    ::execve(exe_s.c_str(), const_cast<char* const*>(argv), envp.data());
    ::_exit(127);
  }
  ::close(down[0]);
  ::close(up[1]);
  track_child(pid);  // killed by the grader's SIGINT/SIGTERM handler
  pid_ = pid;
  to_child_ = down[1];
  from_child_ = up[0];
  ++starts_;
  awaiting_ready_ = true;
}

void RenderWorker::prestart() {
  std::lock_guard lock(mutex_);
  if (pid_ < 0) start();
}

void RenderWorker::await_ready() {
  awaiting_ready_ = false;
  std::uint64_t len = 0;
  auto deadline = Clock::now() + std::chrono::seconds(120);
  std::string text;
  int got = read_all(from_child_, &len, sizeof len, deadline, true);
  if (got == 1 && len < 65536) {
    text.resize(len);
    if (read_all(from_child_, text.data(), len, deadline, true) != 1) text.clear();
  } else if (got == 0) {
    text = "it exited at once (see its message above)";
  }
  start_ms_ += std::chrono::duration<double, std::milli>(Clock::now() - start_time_).count();
  if (text.rfind("ready ", 0) == 0) {
    gl_info_ = nlohmann::json::parse(text.substr(6), nullptr, false);
    if (gl_info_.is_discarded()) gl_info_ = nlohmann::json::object();
    text = "ready";
    if (!gl_info_.empty()) {
      std::error_code ec;
      fs::create_directories(gl_record_path().parent_path(), ec);
      if (!ec) {
        try {
          write_text_atomically(gl_record_path(), gl_info_.dump());
        } catch (const std::exception&) {
          // a read-only cache: the key costs a worker start next time, nothing else
        }
      }
    }
  }
  if (text != "ready") {
    stop();
    throw InternalError(fmt::format("the {}render worker did not start: {}", options_.role.empty() ? "" : options_.role + " ",
                                    text.empty() ? "no answer within 120 s" : text));
  }
}

fs::path RenderWorker::gl_record_path() const {
  char host[256] = "";
  if (gethostname(host, sizeof host - 1) != 0) host[0] = 0;
  return options_.cache_dir / "gl" / (options_.backend + "-" + file_slug(host) + ".json");
}

nlohmann::json RenderWorker::gl_info_for_keys() {
  std::lock_guard lock(mutex_);
  if (!gl_info_.empty()) return gl_info_;
  std::ifstream in(gl_record_path());
  std::ostringstream text;
  if (in) text << in.rdbuf();
  nlohmann::json recorded = nlohmann::json::parse(text.str(), nullptr, false);
  if (recorded.is_object() && recorded.value("backend", "") == options_.backend) return recorded;
  return gl_info();
}

nlohmann::json RenderWorker::run_record(const std::string& backend) {
  nlohmann::json gl = gl_info();
  return {{"shadelab_version", SHADELAB_VERSION},       {"backend", gl.value("backend", backend)},
          {"gl_renderer", gl.value("gl_renderer", "")}, {"gl_version", gl.value("gl_version", "")},
          {"gallivm_perf", gl.value("gallivm_perf", "")}, {"date", utc_now()}};
}

nlohmann::json RenderWorker::gl_info() {
  std::lock_guard lock(mutex_);
  if (!gl_info_.empty()) return gl_info_;  // the same for every start of this binary
  try {
    if (pid_ < 0) start();
    if (awaiting_ready_) await_ready();
  } catch (const InternalError&) {
    // A worker that cannot start says so at its first render; here it only leaves the fields out.
  }
  return gl_info_;
}

void RenderWorker::stop() {
  if (pid_ < 0) return;
  ::close(to_child_);
  ::close(from_child_);
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, nullptr, 0);
  untrack_child(pid_);
  pid_ = to_child_ = from_child_ = -1;
}

RenderResult RenderWorker::render(const RenderJob& job) {
  std::lock_guard lock(mutex_);
  // A worker killed between renders (OOM killer) shows up as a failed write: restart once.
  signal(SIGPIPE, SIG_IGN);
  RenderResult result;
  try {
    if (pid_ < 0) start();
    if (awaiting_ready_) await_ready();
  } catch (const InternalError& e) {
    // A worker that cannot start again (e.g. under a small --memory-mb) is this render's crash,
    // not the end of the whole grade.
    result.outcome = RenderOutcome::crash;
    result.message = e.what();
    return result;
  }
  auto deadline = Clock::now() + std::chrono::milliseconds(long(options_.timeout_s * 1000));
  if (!send_message(to_child_, job.to_json().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))) {
    stop();
    try {
      start();
      await_ready();
    } catch (const InternalError& e) {
      result.outcome = RenderOutcome::crash;
      result.message = e.what();
      return result;
    }
    if (!send_message(to_child_, job.to_json().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))) {
      stop();
      result.outcome = RenderOutcome::crash;
      result.message = "the render worker could not be started";
      return result;
    }
  }
  auto fail = [&](RenderOutcome outcome, std::string message) {
    int status = 0;
    if (outcome == RenderOutcome::crash) {
      ::close(to_child_);
      ::waitpid(pid_, &status, 0);
      if (WIFSIGNALED(status))
        message += fmt::format(" (signal {}: {}; the memory limit is {} MB)", WTERMSIG(status),
                               strsignal(WTERMSIG(status)), options_.memory_mb);
      else if (WIFEXITED(status))
        message += fmt::format(" (exit code {})", WEXITSTATUS(status));
      ::close(from_child_);
      untrack_child(pid_);
      pid_ = to_child_ = from_child_ = -1;
    } else {
      stop();
    }
    result.outcome = outcome;
    result.message = std::move(message);
    return result;
  };
  std::uint64_t len = 0;
  int r = read_all(from_child_, &len, sizeof len, deadline, true);
  if (r < 0)
    return fail(RenderOutcome::timeout,
                fmt::format("the render did not finish within {:.1f} s (an endless or very long loop?)", options_.timeout_s));
  if (r == 0) return fail(RenderOutcome::crash, "the renderer process died while rendering");
  std::string text(len, '\0');
  if (read_all(from_child_, text.data(), len, deadline, true) != 1)
    return fail(RenderOutcome::crash, "the renderer process died while answering");
  nlohmann::json header = nlohmann::json::parse(text);
  std::uint64_t bytes = 0;
  if (read_all(from_child_, &bytes, sizeof bytes, deadline, true) != 1)
    return fail(RenderOutcome::crash, "the renderer process died while answering");
  result.image = Image(header["width"].get<int>(), header["height"].get<int>(), header["channels"].get<int>());
  if (bytes != result.image.pixels.size() * sizeof(float))
    return fail(RenderOutcome::crash, "the renderer process sent a malformed image");
  if (bytes && read_all(from_child_, result.image.pixels.data(), bytes, deadline, true) != 1)
    return fail(RenderOutcome::crash, "the renderer process died while sending the image");
  std::string outcome = header["outcome"];
  for (auto o : {RenderOutcome::ok, RenderOutcome::compile_error, RenderOutcome::input_error, RenderOutcome::timeout,
                 RenderOutcome::crash, RenderOutcome::internal_error})
    if (outcome == to_string(o)) result.outcome = o;
  result.message = header["message"];
  result.stats = header["stats"];
  for (auto& d : header["diagnostics"]) result.diagnostics.push_back(diagnostic_from_json(d));
  return result;
}

}  // namespace shadelab
