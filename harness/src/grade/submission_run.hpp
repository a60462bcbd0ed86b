// What the checks of one submission share: the clock and the budget, the programs and student
// files known to hang, and the progress counters.
#pragma once
#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "shadelab/grade.hpp"
#include "shadelab/shader_source.hpp"
#include "shadelab/util.hpp"

namespace shadelab::grading {

using Clock = std::chrono::steady_clock;

struct SubmissionRun {
  Clock::time_point start = Clock::now();
  double budget_s = 0;                               // 0 = no budget
  std::map<std::string, std::string> hung;           // hang_key → "check C, view V" that timed out
  std::map<std::string, std::uint64_t> file_hashes;  // exercise file → hash of its contents
  std::map<std::string, std::string> hung_files;     // file_key of a student file that hung → where
  std::size_t done = 0, total = 0;
  std::function<void(const GradeProgress&)> progress;

  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
  bool budget_exhausted() const { return budget_s > 0 && elapsed_s() >= budget_s; }
  std::string budget_message(Lang lang) const {
    return tr(lang, Msg::budget_spent, budget_s);
  }

  // What a render's hang depends on: the program, its defines and the exact files compiled for
  // each exercise (path and contents). Camera and uniforms are left out: a loop that ends for
  // some views only is rare, and running it again would cost a whole timeout per check.
  std::string hang_key(const RenderJob& job) {
    std::string key = job.program + "\n" + job.defines.dump() + "\n";
    for (auto& [name, file] : job.exercise_files) key += fmt::format("{}={}\n", name, file_key(file.path));
    return key;
  }

  // A file by path and contents.
  std::string file_key(const std::string& path) {
    auto [it, fresh] = file_hashes.try_emplace(path, 0);
    if (fresh) {
      std::ifstream in(path, std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      it->second = in ? fnv1a(text.str()) : 0;
    }
    return fmt::format("{}:{:016x}", path, it->second);
  }

  // A file by path and the code the compiler sees (shader_source's code_without_comments): the
  // key of an image render, which a comment cannot change. A compile error quotes the file's
  // lines, so it is keyed by file_key.
  std::map<std::string, std::uint64_t> code_hashes;
  std::string code_key(const std::string& path) {
    auto [it, fresh] = code_hashes.try_emplace(path, 0);
    if (fresh) {
      std::ifstream in(path, std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      const std::optional<std::string> code = in ? code_without_comments(text.str()) : std::nullopt;
      it->second = code ? fnv1a("code:" + *code) : fnv1a("file:" + text.str());
    }
    return fmt::format("{}:{:016x}", path, it->second);
  }

  void report(const std::string& lab, const std::string& check, bool finished, Status status = Status::pass) {
    if (finished) ++done;
    if (progress)
      progress(GradeProgress{done, total, lab, check, finished, status, elapsed_s()});
  }
};

}  // namespace shadelab::grading
