#include "plots.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <ostream>

#include "html_text.hpp"
#include "process.hpp"
#include "shadelab/lifecycle.hpp"

namespace shadelab::report {
namespace fs = std::filesystem;

fs::path PlotSet::add(const nlohmann::json& spec) {
  fs::path png = plot_dir_ / fmt::format("plot-{:016x}.png", fnv1a(spec.dump()));
  specs_.emplace(png, spec);
  return png;
}

int PlotSet::made() const {
  int count = 0;
  for (const auto& [png, spec] : specs_) count += fs::exists(png) ? 1 : 0;
  return count;
}

namespace {
// The last lines of the plotter's log, for a note a person can act on.
std::string log_tail(const fs::path& log_file, std::size_t max_chars = 300) {
  std::string text;
  if (!read_file(log_file, text)) return {};
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (text.size() > max_chars) text = "…" + text.substr(text.size() - max_chars);
  return text;
}
}  // namespace

void PlotSet::draw(const fs::path& plot_executable, double timeout_s, std::ostream& log,
                   std::vector<std::string>& notes) {
  std::vector<std::pair<fs::path, fs::path>> missing;  // spec file, png
  fs::create_directories(plot_dir_);
  remove_stale_leftovers(plot_dir_, ".tmp");  // PNGs of a plotter killed mid-write (its own folder)
  for (const auto& [png, spec] : specs_) {
    if (fs::exists(png)) continue;
    fs::path spec_file = png;
    spec_file.replace_extension(".json");
    write_text_atomically(spec_file, spec.dump(2));
    missing.emplace_back(spec_file, png);
  }
  if (missing.empty()) return;

  if (plot_executable.empty()) {
    notes.push_back("Plots left out: shadelab-plot was not found (build it with VTK: install "
                    "libvtk9-dev and configure with -DSHADELAB_WITH_VTK=ON).");
    log << "report: " << notes.back() << "\n";
    return;
  }

  fs::path list_file = plot_dir_ / "plots.txt";
  {
    std::string list;
    for (const auto& [spec, png] : missing) list += spec.string() + "\t" + png.string() + "\n";
    write_text_atomically(list_file, list);
  }

  std::unique_ptr<XvfbServer> xvfb;
  std::vector<std::string> env;
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    // Debian's VTK 9.1 opens an X display even for offscreen windows and segfaults without one.
    fs::path xvfb_path = find_in_path("Xvfb");
    if (xvfb_path.empty()) {
      notes.push_back("Plots left out: DISPLAY is unset and Xvfb is not installed; VTK needs an X "
                      "display (install it with `apt-get install xvfb`).");
      log << "report: " << notes.back() << "\n";
      return;
    }
    try {
      xvfb = std::make_unique<XvfbServer>(xvfb_path, plot_dir_ / "xvfb.log");
    } catch (const std::exception& e) {
      notes.push_back(std::string("Plots left out: ") + e.what() + ".");
      log << "report: " << notes.back() << "\n";
      return;
    }
    log << "report: DISPLAY is unset: started Xvfb on " << xvfb->display()
        << " for the VTK plots (stopped when they are done)\n";
    env.push_back("DISPLAY=" + xvfb->display());
  }

  fs::path plot_log = plot_dir_ / "shadelab-plot.log";
  fs::remove(plot_log);
  ChildExit exit;
  try {
    exit = run_child({plot_executable.string(), "--list", list_file.string()}, env, plot_log, timeout_s);
  } catch (const std::exception& e) {
    notes.push_back(std::string("Plots left out: cannot run shadelab-plot: ") + e.what());
    log << "report: " << notes.back() << "\n";
    return;
  }
  xvfb.reset();
  if (exit.timed_out || exit.signalled || exit.code != 0) {
    int drawn = 0;
    for (const auto& [spec, png] : missing) drawn += fs::exists(png) ? 1 : 0;
    std::string tail = log_tail(plot_log);
    notes.push_back(fmt::format("shadelab-plot {}: {} of {} plots drawn{}", exit.describe(timeout_s), drawn,
                                missing.size(), tail.empty() ? std::string() : " — " + tail));
    log << "report: " << notes.back() << "\n";
  }
}

}  // namespace shadelab::report
