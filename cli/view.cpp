// `shadelab view LAB`: the lab's program in a window, with the submission's functions.
#include <fmt/format.h>

#include <memory>

#include "shadelab/error.hpp"
#include "options.hpp"
#include "verbs.hpp"
#ifdef SHADELAB_HAVE_VIEWER
#include "shadelab/viewer.hpp"
#endif

namespace shadelab::cli {

namespace {
struct ViewArgs {
  std::string lab, submission = "student", root = ".", cache_dir, script;
  std::string lang;  // "" = the lab's [lab] lang
  bool reference = false, no_panel = false, hidden = false;
  std::vector<int> size;
  int bench_frames = 0;
};
}  // namespace

void add_view_verb(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "view", "open a window on the lab's program with the submission's functions (keys: H in the window)");
  cmd->add_option("lab", args->lab, "lab name")->required()->check(lab_name_validator());
  cmd->add_option("--submission", args->submission, "folder holding one folder per lab (default: student)");
  add_lang_option(cmd, args->lang);
  cmd->add_flag("--reference", args->reference, "show the reference's functions only");
  cmd->add_option("--root", args->root, "repository root holding labs/, reference/, student/ (default .)");
  cmd->add_option("--cache", args->cache_dir, "cache folder (default ROOT/.shadelab-cache)");
  cmd->add_option("--size", args->size, "render size: width height (default: the lab's [viewer] size)")
      ->expected(2)
      ->check(size_validator());
  cmd->add_option("--script", args->script,
                  "run FILE's commands (key NAME, frames N, drag DX DY, scroll N, screenshot FILE, wait_for FILE, quit) "
                  "and close");
  cmd->add_flag("--no-panel", args->no_panel, "no parameter panel");
  cmd->add_flag("--hidden", args->hidden, "do not show the window (scripts, benchmarks)");
  cmd->add_option("--bench", args->bench_frames, "draw N frames per technique key and print frames per second")
      ->check(CLI::Range(1, 100000));
  cmd->callback([args, &exit_code] {
#ifdef SHADELAB_HAVE_VIEWER
    ViewerOptions o;
    o.root = args->root;
    o.lab = args->lab;
    o.submission = args->submission;
    o.reference = args->reference;
    o.cache_dir = args->cache_dir;
    if (args->size.size() == 2) o.size = std::array<int, 2>{args->size[0], args->size[1]};
    o.script = args->script;
    o.panel = !args->no_panel;
    o.hidden = args->hidden;
    o.bench_frames = args->bench_frames;
    if (!args->lang.empty()) o.lang = parse_lang(args->lang);
    exit_code = run_viewer(o);
#else
    (void)exit_code;
    throw InputError("this shadelab was built without the viewer: install libglfw3-dev and libimgui-dev and "
                     "configure with -DSHADELAB_WITH_GLFW=ON");
#endif
  });
}

}  // namespace shadelab::cli
