// `shadelab view`: a lab's program in a window, with the submission's functions, keys and
// sliders from the lab's [viewer] table, live reload and a live FLIP difference.
#pragma once
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "shadelab/messages.hpp"

namespace shadelab {

struct ViewerOptions {
  std::filesystem::path root = ".";          // holds labs/, reference/, student/ (the templates)
  std::string lab;
  std::filesystem::path submission = "student";
  bool reference = false;                    // show the reference's functions only
  std::filesystem::path cache_dir;           // generated textures; empty = root/.shadelab-cache
  std::optional<std::array<int, 2>> size;    // render size; default [viewer] size
  std::filesystem::path script;              // key presses, frame counts, screenshots (tests)
  bool panel = true;                         // the Dear ImGui parameter panel
  bool hidden = false;                       // no visible window (scripts, benchmarks)
  int bench_frames = 0;                      // > 0: frames per technique key, print frames per second
  std::optional<Lang> lang;                  // key labels and titles (--lang); unset = the lab's [lab] lang
};

// Runs the viewer until its window closes or the script ends. Returns the exit code (0, or 1
// when a script's expectation failed); throws InputError for bad input (no display, bad lab.toml).
int run_viewer(const ViewerOptions& options);

}  // namespace shadelab
