// The viewer's loop: keys and mouse change the ViewerState, the renderer draws the state's job
// into the window's context, Display puts it on screen, Dear ImGui draws the panel on top.
// Live reload: the submission's lab folder is polled every frame; a change that compiles is
// shown at once (and copied as the last good program), one that does not keeps the last good
// program on screen and shows the error, located in the student's file.
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>   // Debian ships the backends inside libimgui.a
#include <backends/imgui_impl_opengl3.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <thread>

#include "shadelab/error.hpp"
#include "shadelab/lab.hpp"
#include "shadelab/messages.hpp"
#include "shadelab/metrics.hpp"
#include "shadelab/renderer.hpp"
#include "shadelab/text.hpp"
#include "shadelab/util.hpp"
#include "shadelab/viewer.hpp"
#include "viewer/config.hpp"
#include "viewer/display.hpp"
#include "viewer/panel_cache.hpp"
#include "viewer/platform_glfw.hpp"
#include "viewer/script.hpp"
#include "viewer/state.hpp"
#include "viewer/viewer_app.hpp"

namespace shadelab {
namespace fs = std::filesystem;
using namespace viewer;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kPanelWidth = 330;

// Modification times of every file under the folder: a change means reload.
std::map<std::string, fs::file_time_type> snapshot_times(const fs::path& dir) {
  std::map<std::string, fs::file_time_type> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file(ec)) out[it->path().string()] = it->last_write_time(ec);
  return out;
}

}  // namespace

Viewer::Viewer(const ViewerOptions& o) : o_(o) {
  root_ = fs::absolute(o.root).lexically_normal();
  lab_ = load_lab(root_ / "labs" / o.lab, o.lang);
  ViewerConfig config = load_viewer_config(lab_);
  if (o.size) config.size = *o.size;
  state_ = std::make_unique<ViewerState>(lab_, config);
  reference_dir_ = fs::weakly_canonical(root_ / "reference" / o.lab);
  submission_dir_ = fs::absolute(o.submission / o.lab).lexically_normal();
  if (!o.reference && !fs::is_directory(submission_dir_))
    throw InputError("no such submission folder (pass --submission DIR holding one folder per lab, or --reference)",
                     submission_dir_);
  if (!o.script.empty()) script_ = load_script(o.script);
  cache_dir_ = cache_folder(root_, o.cache_dir);
  last_good_dir_ = cache_dir_ / "viewer" / fmt::format("last_good.{}", ::getpid()) / o.lab;
  refresh_sources();
  const auto [w, h] = state_->config().size;
  platform_ = std::make_unique<GlfwPlatform>(w + (o.panel ? kPanelWidth : 0), h, title(), !o.hidden);
  renderer_ = std::make_unique<Renderer>(*platform_, root_, cache_dir_, fs::current_path());
  display_ = std::make_unique<Display>();
  glfwSetWindowUserPointer(platform_->window(), this);
  glfwSetKeyCallback(platform_->window(), [](GLFWwindow* win, int key, int, int action, int) {
    auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(win));
    if (self->panel_ && ImGui::GetIO().WantCaptureKeyboard) return;
    if (action == GLFW_PRESS || action == GLFW_REPEAT) self->on_key(key);
  });
  glfwSetCursorPosCallback(platform_->window(), [](GLFWwindow* win, double x, double y) {
    auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(win));
    if (self->panel_ && ImGui::GetIO().WantCaptureMouse) return;
    if (glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) self->drag(x - self->mouse_x_, y - self->mouse_y_);
    self->mouse_x_ = x, self->mouse_y_ = y;
  });
  glfwSetScrollCallback(platform_->window(), [](GLFWwindow* win, double, double dy) {
    auto* self = static_cast<Viewer*>(glfwGetWindowUserPointer(win));
    if (self->panel_ && ImGui::GetIO().WantCaptureMouse) return;
    self->scroll(dy);
  });
  if (o.panel) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the student's folder
    ImGui_ImplGlfw_InitForOpenGL(platform_->window(), true);  // chains the callbacks above
    ImGui_ImplOpenGL3_Init("#version 330");
    panel_cache_ = std::make_unique<PanelCache>();
    panel_ = true;
  }
  times_ = snapshot_times(submission_dir_);
  print_keys();
}

Viewer::~Viewer() {
  if (panel_) {
    panel_cache_.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  display_.reset();
  renderer_.reset();
  std::error_code ec;
  fs::remove_all(last_good_dir_.parent_path(), ec);
}

void Viewer::print_keys() const {
  const Lang lang = lab_.lang;
  fmt::print("{}\n", tr(lang, Msg::viewer_keys_title, o_.lab));
  for (const KeyBinding& k : state_->config().keys) fmt::print("  {:<9} {}\n", k.key, k.label);
  const std::pair<const char*, Msg> own[] = {
      {"mouse", Msg::viewer_key_mouse},
      {"T", state_->config().time_uniform.empty() ? Msg::viewer_key_time_none : Msg::viewer_key_time},
      {"TAB", Msg::viewer_key_tab}, {"D", Msg::viewer_key_flip}, {"S", Msg::viewer_key_screenshot},
      {"R", Msg::viewer_key_camera}, {"H", Msg::viewer_key_help}, {"Q, ESC", Msg::viewer_key_quit}};
  for (const auto& [key, text] : own) fmt::print("  {:<9} {}\n", key, tr(lang, text));
  for (const ExerciseSource& s : sources_) fmt::print("  {:<24} {}\n", s.file, s.why);
  std::fflush(stdout);
}

void Viewer::on_key(int key) {
  dirty_ = true;
  if (state_->press(key)) return;
  static int shots = 0;
  switch (key) {
    case GLFW_KEY_T: state_->playing = !state_->playing; break;
    case GLFW_KEY_TAB: state_->show_reference = !state_->show_reference; break;
    case GLFW_KEY_D: state_->show_difference = !state_->show_difference; break;
    case GLFW_KEY_R: state_->reset_camera(); break;
    case GLFW_KEY_H: print_keys(), help_ = !help_; break;
    case GLFW_KEY_S: screenshot(fmt::format("shadelab-view-{}.png", ++shots)); break;
    case GLFW_KEY_Q:
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(platform_->window(), GLFW_TRUE); break;
    default: dirty_ = false;
  }
  glfwSetWindowTitle(platform_->window(), title().c_str());
}

void Viewer::check_reload() {
  if (o_.reference) return;
  auto now = snapshot_times(submission_dir_);
  if (now == times_) return;
  times_ = std::move(now);
  refresh_sources();
  shown_key_.clear();  // redraw: the same job now reads other files
  heat_key_.clear();
  dirty_ = true;
  glfwSetWindowTitle(platform_->window(), title().c_str());
}

void Viewer::draw_frame() {
  const auto [w, h] = state_->config().size;
  bool reference_side = state_->show_reference || o_.reference;
  RenderJob job = state_->job(reference_dir_, sources_, reference_side, submission_dir_);
  std::string key = job.to_json().dump();
  if (key != shown_key_) {
    auto t0 = Clock::now();
    RenderResult r = renderer_->draw(job);
    if (r.outcome == RenderOutcome::compile_error && !reference_side) {
      // Keep the last good program: the same job on the copy taken when it last compiled.
      std::string text;
      for (auto& d : r.diagnostics) text += printable(d.format()) + "\n";
      if (text.empty()) text = printable(r.message) + "\n";
      if (text != error_text_) fmt::print(stderr, "{}\n{}", tr(lab_.lang, Msg::viewer_compile_error), text);
      error_text_ = text;
      if (have_last_good_) r = renderer_->draw(state_->job(reference_dir_, sources_, false, last_good_dir_));
    } else if (r.outcome == RenderOutcome::ok && !reference_side) {
      if (!error_text_.empty()) fmt::print(stderr, "{}\n", tr(lab_.lang, Msg::viewer_compiles_again));
      error_text_.clear();
      std::error_code ec;
      fs::remove_all(last_good_dir_, ec);
      fs::create_directories(last_good_dir_.parent_path(), ec);
      fs::copy(submission_dir_, last_good_dir_, fs::copy_options::recursive, ec);
      have_last_good_ = !ec;
    }
    if (r.outcome != RenderOutcome::ok && r.outcome != RenderOutcome::compile_error)
      throw InputError(fmt::format("the viewer cannot draw {}: {}", o_.lab, printable(r.message)));
    last_draw_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    shown_key_ = key;
  }
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(platform_->window(), &fw, &fh);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fw, fh);
  glClearColor(0.12f, 0.12f, 0.13f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (state_->show_difference) {
    // FLIP of the two sides, on the CPU: recomputed only when what is shown changes.
    RenderJob sub = state_->job(reference_dir_, sources_, false, submission_dir_);
    RenderJob ref = state_->job(reference_dir_, sources_, true, submission_dir_);
    std::string hk = sub.to_json().dump() + ref.to_json().dump();
    if (hk != heat_key_) {
      RenderResult a = renderer_->render(ref), b = renderer_->render(sub);
      if (a.outcome == RenderOutcome::ok && b.outcome == RenderOutcome::ok) {
        FlipResult f = flip(display_srgb8(a.image), display_srgb8(b.image));
        flip_mean_ = f.mean;
        display_->upload(apply_magma(f.error_map));
      }
      heat_key_ = hk;
      shown_key_.clear();  // the renderer's framebuffer now holds the last of these two
    }
    display_->show(display_->heat_texture(), false, 0, fh - h, w, h);
  } else {
    display_->show(renderer_->color_texture(), true, 0, fh - h, w, h);
  }
}

void Viewer::draw_panel(double frame_ms) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  const auto [w, h] = state_->config().size;
  int ww = 0, wh = 0;
  glfwGetWindowSize(platform_->window(), &ww, &wh);
  ImGui::SetNextWindowPos(ImVec2(float(w), 0));
  ImGui::SetNextWindowSize(ImVec2(float(std::max(ww - w, 200)), float(wh)));
  ImGui::Begin(lab_.name.c_str(), nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  bool ref = state_->show_reference || o_.reference;
  const Lang lang = lab_.lang;
  ImGui::TextUnformatted(
      tr(lang, ref ? Msg::viewer_showing_reference : Msg::viewer_showing_submission, state_->show_difference ? " / FLIP" : "")
          .c_str());
  if (state_->show_difference && flip_mean_ >= 0) ImGui::TextUnformatted(tr(lang, Msg::viewer_flip_mean, flip_mean_).c_str());
  // The times change every frame: shown four times a second, so that they can be read and the
  // panel is not drawn again every frame (PanelCache).
  if (auto now = Clock::now(); now - times_shown_at_ > std::chrono::milliseconds(250)) {
    shown_frame_ms_ = frame_ms, shown_draw_ms_ = last_draw_ms_, times_shown_at_ = now;
  }
  ImGui::TextUnformatted(tr(lang, Msg::viewer_frame_ms, shown_frame_ms_, shown_draw_ms_).c_str());
  ImGui::Separator();
  for (const ExerciseSource& s : sources_)
    ImGui::TextColored(s.from_submission ? ImVec4(0.6f, 1, 0.6f, 1) : ImVec4(1, 0.85f, 0.5f, 1), "%s: %s", s.file.c_str(),
                       s.why.c_str());
  if (!error_text_.empty()) {
    ImGui::Separator();
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", tr(lang, Msg::viewer_panel_compile_error, error_text_).c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::Separator();
  for (const Slider& sl : state_->config().sliders) {
    float v = float(state_->uniform_number(sl.uniform));
    if (ImGui::SliderFloat(sl.uniform.c_str(), &v, float(sl.min), float(sl.max), "%.4f")) {
      state_->set_uniform(sl.uniform, v);
      dirty_ = true;
    }
  }
  ImGui::Separator();
  for (const KeyBinding& k : state_->config().keys)
    if (ImGui::Button(fmt::format("{}##{}", k.key, k.line).c_str())) on_key(k.code);
    else ImGui::SameLine(), ImGui::TextUnformatted(k.label.c_str());
  ImGui::TextWrapped("%s", state_->summary().c_str());
  if (help_) ImGui::TextWrapped("%s", tr(lang, Msg::viewer_help_line).c_str());
  ImGui::End();
  ImGui::Render();
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(platform_->window(), &fw, &fh);
  const int x = ww > 0 ? int(std::lround(double(w) * fw / ww)) : w;  // window -> framebuffer pixels
  panel_cache_->show(ImGui::GetDrawData(), fw, fh, x, 0, fw - x, fh);
}

int Viewer::run() {
  int exit_code = 0;
  auto last = Clock::now();
  double frame_ms = 0;
  bool scripted = !script_.empty() || !o_.script.empty();
  while (!glfwWindowShouldClose(platform_->window())) {
    // Idle without a script: wait for events, but wake to notice a saved file.
    if (scripted || state_->playing || dirty_) glfwPollEvents();
    else glfwWaitEventsTimeout(0.05);
    auto now = Clock::now();
    double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    frame_ms = dt * 1000.0;
    state_->advance(dt);
    check_reload();
    draw_frame();
    dirty_ = false;
    if (scripted && !step_script(exit_code)) break;
    if (panel_) draw_panel(frame_ms);
    glfwSwapBuffers(platform_->window());
  }
  return exit_code;
}

int run_viewer(const ViewerOptions& options) {
  Viewer v(options);
  return options.bench_frames > 0 ? v.bench() : v.run();
}

}  // namespace shadelab
