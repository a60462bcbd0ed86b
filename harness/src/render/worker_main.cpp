// The child side of a render worker (`shadelab __worker`): creates the GL platform it was asked
// for, says ready (with GL_RENDERER), then renders the jobs that come down its pipe until EOF.
// The grader's side (RenderWorker: start, limits, timeouts) is GL-free, in harness/src/worker/.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <thread>

#include "shadelab/error.hpp"
#include "shadelab/gl_platform.hpp"
#include "shadelab/renderer.hpp"
#include "worker/wire.hpp"

namespace shadelab {
namespace fs = std::filesystem;
using wire::read_all;
using wire::send_message;
using wire::write_all;

namespace {

// The grader's death must end this process even mid-render (an endless loop never returns from
// glFinish), however the grader dies (kill -9 included). Not PR_SET_PDEATHSIG: it fires when the
// forking *thread* ends, and the reference worker is restarted from a std::async thread that
// ends with its check. The job pipe is the lifeline instead: only the grader holds its write end
// (O_CLOEXEC), so once the grader is gone poll reports POLLHUP — at once if it died before this
// thread started, which closes the race between fork and watch.
void exit_when_parent_is_gone(int in_fd) {
  auto watch = [in_fd] {
    pollfd pfd{in_fd, 0, 0};  // no events asked: POLLHUP and POLLERR are always reported
    for (;;) {
      int r = ::poll(&pfd, 1, -1);
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) return;  // cannot watch: the read loop still ends at EOF between renders
      if (pfd.revents & (POLLHUP | POLLERR | POLLNVAL)) ::_exit(0);
    }
  };
  try {
    std::thread(watch).detach();
  } catch (const std::system_error&) {
    // No thread under a tiny --memory-mb: the worker still ends at EOF between renders.
  }
}

// Test hook (tests/cli/lifecycle_cases.sh): with SHADELAB_TEST_KILL_REFERENCE_WORKER_ONCE=FILE,
// the reference worker dies in the middle of a render while FILE does not exist yet, and creates
// it, so it dies exactly once and the grader's retry on a fresh worker is exercised for real.
void test_hook_kill_reference_once() {
  const char* marker = std::getenv("SHADELAB_TEST_KILL_REFERENCE_WORKER_ONCE");
  const char* role = std::getenv("SHADELAB_WORKER_ROLE");
  if (!marker || !*marker || !role || std::strcmp(role, "reference") != 0) return;
  int fd = ::open(marker, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return;
  ::close(fd);
  ::raise(SIGKILL);
}

}  // namespace

int run_render_worker(int in_fd, int out_fd, const fs::path& root, const fs::path& cache_dir,
                      const fs::path& display_base, const std::string& backend) {
  exit_when_parent_is_gone(in_fd);
  // Create the GL context (and load LLVM) before saying ready, so that start-up time never
  // counts against a render's time limit.
  std::unique_ptr<GLPlatform> platform;
  std::unique_ptr<Renderer> renderer;
  std::string startup_error;
  try {
    platform = create_offscreen_platform(backend);
    renderer = std::make_unique<Renderer>(*platform, root, cache_dir, display_base);
  } catch (const std::exception& e) {
    startup_error = e.what();
  }
  // "ready" and what the GL context is, for the grade's run record and the reference cache key.
  std::string ready = startup_error;
  if (startup_error.empty())
    ready = "ready " + nlohmann::json({{"backend", platform->backend()},
                                       {"gl_renderer", platform->gl_renderer()},
                                       {"gl_version", platform->gl_version()},
                                       // llvmpipe's JIT flags (RenderWorker sets nopt for grading)
                                       {"gallivm_perf", std::getenv("GALLIVM_PERF") ? std::getenv("GALLIVM_PERF") : ""}})
                           .dump();
  if (!send_message(out_fd, ready)) return 1;
  if (!renderer) return 3;
  for (;;) {
    std::uint64_t len = 0;
    if (read_all(in_fd, &len, sizeof len, {}, false) != 1) return 0;  // parent closed: done
    std::string text(len, '\0');
    if (read_all(in_fd, text.data(), len, {}, false) != 1) return 0;
    test_hook_kill_reference_once();
    RenderResult result;
    try {
      result = renderer->render(RenderJob::from_json(nlohmann::json::parse(text)));
    } catch (const InputError& e) {
      result.outcome = RenderOutcome::input_error;
      result.message = e.located();
    } catch (const std::exception& e) {
      result.outcome = RenderOutcome::internal_error;
      result.message = e.what();
    }
    nlohmann::json header = {{"outcome", to_string(result.outcome)},
                             {"message", result.message},
                             {"stats", result.stats},
                             {"width", result.image.width},
                             {"height", result.image.height},
                             {"channels", result.image.channels}};
    nlohmann::json diags = nlohmann::json::array();
    for (auto& d : result.diagnostics) diags.push_back(diagnostic_to_json(d));
    header["diagnostics"] = diags;
    std::uint64_t bytes = result.image.pixels.size() * sizeof(float);
    if (!send_message(out_fd, header.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) || !write_all(out_fd, &bytes, sizeof bytes) ||
        !write_all(out_fd, result.image.pixels.data(), bytes))
      return 1;
  }
}

}  // namespace shadelab
