// The viewer without a person at the keys: a --script's steps (keys, drags, frames, waits) and
// screenshots, for the tests, and --bench's frames per second of each technique.
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "shadelab/error.hpp"
#include "shadelab/image.hpp"
#include "viewer/viewer_app.hpp"

namespace shadelab::viewer {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void Viewer::screenshot(const fs::path& file) {
  const auto [w, h] = state_->config().size;
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(platform_->window(), &fw, &fh);
  write_image(file, Display::read_window(0, fh - h, w, h));
  fmt::print("wrote {} ({}x{}, {})\n", file.string(), w, h, state_->summary());
  std::fflush(stdout);
}

// Runs script commands until one needs frames; false when the script is over.
bool Viewer::step_script(int& exit_code) {
  if (frames_left_ > 0) return --frames_left_, true;
  while (script_pos_ < script_.size()) {
    const ScriptCommand& c = script_[script_pos_];
    if (c.verb == "wait_for") {
      if (!fs::exists(c.arg)) {
        if (wait_started_ == Clock::time_point{}) wait_started_ = Clock::now();
        if (Clock::now() - wait_started_ > std::chrono::seconds(60)) {
          fmt::print(stderr, "{}:{}: {} did not appear within 60 s\n", o_.script.string(), c.line, c.arg);
          exit_code = 1;
          return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        return true;
      }
      wait_started_ = {};
    }
    ++script_pos_;
    if (c.verb == "key") {
      int code = key_code(c.arg);
      if (!code) throw InputError(fmt::format("unknown key '{}'", c.arg), o_.script, c.line);
      on_key(code);
    } else if (c.verb == "frames") {
      frames_left_ = int(c.x);
      if (frames_left_ > 0) return --frames_left_, true;
    } else if (c.verb == "drag") {
      drag(c.x, c.y);
    } else if (c.verb == "scroll") {
      scroll(c.x);
    } else if (c.verb == "screenshot") {
      screenshot(c.arg);
    } else if (c.verb == "quit") {
      return false;
    }
  }
  return false;
}

namespace {
// CPU seconds (user + system) of the whole process (every llvmpipe thread) or of this thread.
double cpu_seconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

// Frames per second of each technique key (and the start state): every frame redrawn. Beside
// it the CPU time per frame, which depends less on the machine's load: all threads (the main
// thread's vertex work and binning, llvmpipe's rasterizer threads' fragment shading) and the
// main thread alone.
int Viewer::bench() {
  struct Row {
    std::string key, label;
    std::vector<double> fps, cpu_ms, main_ms;
  };
  std::vector<Row> rows = {{"-", "start state", {}, {}, {}}};
  for (const KeyBinding& k : state_->config().keys)
    if (!k.defines.empty() || !k.variants.empty()) rows.push_back({k.key, k.label, {}, {}, {}});
  ViewerState start = *state_;
  for (int run = 0; run < 3; ++run)
    for (Row& row : rows) {
      *state_ = start;
      if (row.key != "-") state_->press(key_code(row.key));
      shown_key_.clear();
      draw_frame();  // compiles the program outside the timing
      glfwSwapBuffers(platform_->window());
      auto t0 = Clock::now();
      double cpu0 = cpu_seconds(RUSAGE_SELF), main0 = cpu_seconds(RUSAGE_THREAD);
      for (int f = 0; f < o_.bench_frames; ++f) {
        glfwPollEvents();
        shown_key_.clear();
        draw_frame();
        if (panel_) draw_panel(0);
        glfwSwapBuffers(platform_->window());
      }
      glFinish();
      row.fps.push_back(o_.bench_frames / std::chrono::duration<double>(Clock::now() - t0).count());
      row.cpu_ms.push_back(1000.0 * (cpu_seconds(RUSAGE_SELF) - cpu0) / o_.bench_frames);
      row.main_ms.push_back(1000.0 * (cpu_seconds(RUSAGE_THREAD) - main0) / o_.bench_frames);
    }
  const auto [w, h] = state_->config().size;
  fmt::print("{} at {}x{} on {} ({} frames, median of 3 runs)\n", o_.lab, w, h, platform_->gl_renderer(), o_.bench_frames);
  fmt::print("| key | technique | frames per second | CPU ms per frame | of which main thread |\n|---|---|---|---|---|\n");
  for (Row& row : rows) {
    for (auto* v : {&row.fps, &row.cpu_ms, &row.main_ms}) std::sort(v->begin(), v->end());
    fmt::print("| {} | {} | {:.1f} | {:.1f} | {:.1f} |\n", row.key, row.label, row.fps[1], row.cpu_ms[1], row.main_ms[1]);
  }
  return 0;
}

}  // namespace shadelab::viewer
