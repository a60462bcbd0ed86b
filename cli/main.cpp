// shadelab: grade lab shaders against the reference, compare images, write the report.
// Typed errors map to exit codes: 0 ran (whatever the score), 2 bad usage or input, 3 internal
// (compare: 0 pass, 1 warn, 2 fail, 4 bad usage or input; README says where 1 is used).
#include <fmt/format.h>
#include <malloc.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "shadelab/error.hpp"
#include "shadelab/lifecycle.hpp"
#include "shadelab/renderer.hpp"
#include "shadelab/text.hpp"
#include "verbs.hpp"

int main(int argc, char** argv) {
  // Images of a grade (256 KiB a 128x128 RGBA render, several per view) are over glibc's mmap
  // threshold: each was a fresh mapping, zero-filled page by page, then unmapped again. Freed
  // memory kept for reuse took 2 s of page faults and memset out of a 7 s whole-submission grade
  // (render worker included: it is this executable). 32 MiB is glibc's largest threshold.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  // The render worker is this same executable, started by RenderWorker with pipes on fds 3 and 4.
  if (argc == 6 && std::strcmp(argv[1], "__worker") == 0) {
    try {
      return shadelab::run_render_worker(3, 4, argv[2], argv[3], argv[4], argv[5]);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "shadelab worker: %s\n", e.what());
      return 3;
    }
  }
  // Ctrl-C or SIGTERM of any verb kills its render workers and removes its temp files.
  shadelab::install_termination_handlers();
  CLI::App app{"shadelab — grade and explain the shaders of the lab \"Textures et Shaders avancés\""};
  app.require_subcommand(1);
  app.set_version_flag("--version", "shadelab 0.1");
  int exit_code = 0;
  shadelab::cli::add_grade_verb(app, exit_code);
  shadelab::cli::add_list_verb(app, exit_code);
  shadelab::cli::add_render_verb(app, exit_code);
  shadelab::cli::add_compare_verb(app, exit_code);
  shadelab::cli::add_report_verb(app, exit_code);
  shadelab::cli::add_gradescope_verb(app, exit_code);
  shadelab::cli::add_bench_verb(app, exit_code);
  shadelab::cli::add_stress_verb(app, exit_code);
  shadelab::cli::add_view_verb(app, exit_code);
  shadelab::cli::add_mutate_verb(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    // compare's 2 means "the images differ too much": its usage errors are 4.
    if (app.got_subcommand("compare")) return shadelab::cli::kCompareBadInput;
    return int(shadelab::ExitCode::bad_input);
  } catch (const shadelab::InputError& e) {
    fmt::print(stderr, "error: {}\n", shadelab::printable(e.located()));
    return int(shadelab::ExitCode::bad_input);
  } catch (const std::exception& e) {
    fmt::print(stderr, "internal error: {}\n(this is a shadelab bug or a broken installation; please report it)\n",
               shadelab::printable(e.what()));
    return int(shadelab::ExitCode::internal);
  }
  return exit_code;
}
