// What a shadelab process leaves behind when it ends, normally or not: child processes it
// started (render workers, Xvfb, the plotter) and half-written files. Outputs are written to a
// temp file beside them and renamed; temp names carry the writer's pid, so a later run can tell
// a dead writer's leftover from a file a live process is still writing.
#pragma once
#include <sys/types.h>

#include <filesystem>
#include <string_view>

namespace shadelab {

// On SIGINT, SIGTERM and SIGHUP: kill the tracked children, remove the tracked temp files, then
// die of the same signal (a shell reports 130, 143, 129). A signal ignored at start (e.g. SIGINT
// of a background job) stays ignored. Call once, early, from the main thread.
void install_termination_handlers();

// Child processes the termination handlers kill. Untrack after reaping (the pid may be reused).
void track_child(pid_t pid);
void untrack_child(pid_t pid);

// A temp file beside `final_path`, "<name>.tmp<pid>.<n>", that the termination handlers remove
// while it exists and the destructor removes unless commit() moved it into place.
class TempFile {
public:
  explicit TempFile(std::filesystem::path final_path);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::filesystem::path& path() const { return temp_; }
  // Renames the temp file onto the final path (atomic within one folder).
  void commit(std::error_code& error);
  void commit();

private:
  std::filesystem::path final_, temp_;
  int slot_ = -1;
  bool committed_ = false;
};

// True when `pid` names no live process (kill(pid, 0) says so; EPERM counts as alive).
bool process_is_dead(pid_t pid);

// The pid written after `marker` in `name` ("x.json.tmp123.4" with ".tmp" → 123), or -1 when
// the marker is not followed by digits and then the end, '.' or '-'.
pid_t leftover_pid(std::string_view name, std::string_view marker);

// Removes the temp files of `final_path` ("<name>.tmp<pid>…") that dead processes left beside it.
void remove_stale_temps(const std::filesystem::path& final_path);

// Removes every entry of `dir` (files or folders) whose name holds `marker` followed by the pid
// of a dead process: e.g. ".tmp" in a cache folder, ".partial" in the report's data folder.
// Only for folders shadelab owns. Returns how many were removed.
int remove_stale_leftovers(const std::filesystem::path& dir, std::string_view marker);

}  // namespace shadelab
