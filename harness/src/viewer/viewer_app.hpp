// The viewer (internal to the viewer module): one window on one lab, its state, renderer and
// display. viewer.cpp has the interactive side (window, keys and mouse, live reload, drawing, the
// panel, the loop); viewer_unattended.cpp the side without a person (--script steps and
// screenshots, --bench frame rates).
#pragma once
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "shadelab/lab.hpp"
#include "shadelab/renderer.hpp"
#include "shadelab/viewer.hpp"
#include "viewer/config.hpp"
#include "viewer/display.hpp"
#include "viewer/panel_cache.hpp"
#include "viewer/platform_glfw.hpp"
#include "viewer/script.hpp"
#include "viewer/state.hpp"

namespace shadelab::viewer {

class Viewer {
public:
  explicit Viewer(const ViewerOptions& o);
  ~Viewer();

  int run();
  int bench();

private:
  void on_key(int key);
  void drag(double dx, double dy) { state_->orbit(-dx * 0.4, dy * 0.4), dirty_ = true; }
  void scroll(double steps) { state_->zoom(std::pow(0.9, steps)), dirty_ = true; }
  void refresh_sources() {
    sources_ = exercise_sources(lab_, submission_dir_, root_ / "student" / o_.lab, o_.reference);
  }
  std::string title() const {
    int mine = int(std::count_if(sources_.begin(), sources_.end(), [](auto& s) { return s.from_submission; }));
    return fmt::format("shadelab view {} — {}{} ({} of {} exercise files yours)", o_.lab,
                       state_->show_reference ? "reference" : "submission", state_->show_difference ? ", FLIP difference" : "",
                       mine, sources_.size());
  }
  void print_keys() const;
  void check_reload();
  void draw_frame();
  void draw_panel(double frame_ms);
  bool step_script(int& exit_code);
  void screenshot(const std::filesystem::path& file);

  ViewerOptions o_;
  std::filesystem::path root_, reference_dir_, submission_dir_, cache_dir_, last_good_dir_;
  Lab lab_;
  std::unique_ptr<ViewerState> state_;
  std::vector<ExerciseSource> sources_;
  std::unique_ptr<GlfwPlatform> platform_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<Display> display_;
  std::unique_ptr<PanelCache> panel_cache_;
  bool panel_ = false, dirty_ = true, have_last_good_ = false, help_ = false;
  double mouse_x_ = 0, mouse_y_ = 0;
  std::map<std::string, std::filesystem::file_time_type> times_;
  std::string error_text_, shown_key_, heat_key_;
  double flip_mean_ = -1, last_draw_ms_ = 0, shown_frame_ms_ = 0, shown_draw_ms_ = 0;
  std::chrono::steady_clock::time_point times_shown_at_{};
  std::vector<ScriptCommand> script_;
  std::size_t script_pos_ = 0;
  int frames_left_ = 0;
  std::chrono::steady_clock::time_point wait_started_{};
};

}  // namespace shadelab::viewer
