// Grade results cached for the report: data/<name>/grade.json + its images, reused while
// nothing that could change them (the submission, labs/, reference/, the grader itself) is newer.
#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include "html_text.hpp"
#include "shadelab/error.hpp"
#include "shadelab/lifecycle.hpp"
#include "shadelab/report.hpp"

namespace shadelab::report {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json cache_key(const GradeOptions& grade) {
  std::error_code error;
  fs::path submission = fs::weakly_canonical(grade.submission, error);
  return {{"submission", submission.string()},
          {"seed", grade.seed},
          {"labs", grade.labs},
          {"root", fs::weakly_canonical(grade.root, error).string()},
          {"timeout_s", grade.render_timeout_s},
          {"memory_mb", grade.worker_memory_mb},
          {"backend", grade.backend},
          {"budget_s", grade.budget_s},
          {"hints", grade.hints},
          {"lang", grade.lang ? std::string(lang_code(*grade.lang)) : std::string()},
          {"content", content_fingerprint({grade.submission, grade.root / "labs", grade.root / "reference"})}};
}

}  // namespace

SubmissionResult grade_with_cache(const GradeCacheOptions& options, bool* reused) {
  const GradeOptions& base = options.grade;
  if (!fs::is_directory(base.submission))
    throw InputError("no such submission folder; give a folder holding one subfolder per lab (e.g. student/)",
                     base.submission);
  std::string name = options.name;
  if (name.empty()) {
    std::error_code error;
    name = fs::weakly_canonical(base.submission, error).filename().string();
    if (name.empty()) name = "submission";
  }
  const fs::path folder = options.data_dir / slug(name);
  const fs::path grade_file = folder / "grade.json";
  const fs::path key_file = folder / "cache.json";
  const json key = cache_key(base);

  std::error_code error;
  if (fs::exists(grade_file, error) && fs::exists(key_file, error)) {
    std::string key_text;
    bool same_key = false;
    if (read_file(key_file, key_text)) {
      json stored = json::parse(key_text, nullptr, false);
      same_key = !stored.is_discarded() && stored == key;
    }
    auto made = fs::last_write_time(grade_file, error);
    // The content is in the key; only a rebuilt grader (which may grade differently) is dated.
    auto grader_built = fs::last_write_time("/proc/self/exe", error);
    if (same_key && !error && made > grader_built) {
      if (reused) *reused = true;
      SubmissionResult result = load_grade_json(grade_file, name);
      return result;
    }
  }

  // Graded into a fresh sibling folder, then swapped in: an interrupted run leaves the old
  // result (or nothing), never a grade.json next to half of its images.
  // pid and thread: `report --jobs` grades several submissions in one process.
  // The pid in the name tells a killed run's leftover (swept here, by any later run) from a
  // folder another live `report` is still filling.
  const fs::path partial = options.data_dir / (slug(name) + fmt::format(".partial{}.{}", getpid(),
                                                                        std::hash<std::thread::id>{}(std::this_thread::get_id())));
  remove_stale_leftovers(options.data_dir, ".partial");
  fs::remove_all(partial, error);
  fs::create_directories(partial);
  GradeOptions grade = base;
  grade.image_dir = partial;
  grade.showcases = true;
  grade.sweeps = true;
  GradeResult result;
  try {
    result = grade_submission(grade);
    write_json_atomically(partial / "grade.json", result);
    write_json_atomically(partial / "cache.json", key);
  } catch (...) {
    fs::remove_all(partial, error);
    throw;
  }
  fs::remove_all(folder, error);
  fs::rename(partial, folder);
  if (reused) *reused = false;
  SubmissionResult loaded = load_grade_json(grade_file, name);
  return loaded;
}

}  // namespace shadelab::report
