// Termination handlers, tracked children and temp files, and the sweep of what dead runs left.
// The handlers run on any thread at any moment: they only read lock-free atomics and fixed
// buffers and call async-signal-safe functions (kill, unlink, signal, raise).
#include "shadelab/lifecycle.hpp"

#include <fmt/format.h>
#include <limits.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

namespace shadelab {
namespace fs = std::filesystem;

namespace {

static_assert(std::atomic<int>::is_always_lock_free && std::atomic<pid_t>::is_always_lock_free);

// Enough for two workers and an Xvfb per `report --jobs` thread; past that a child is simply not
// tracked and dies with its lifeline (see worker.cpp) instead of at once.
constexpr int kChildSlots = 64;
std::atomic<pid_t> g_children[kChildSlots];

// 0 free, 1 being filled, 2 armed (the handler may unlink `path`).
struct TempSlot {
  std::atomic<int> state{0};
  char path[PATH_MAX];
};
constexpr int kTempSlots = 64;
TempSlot g_temps[kTempSlots];

// A forked child runs the parent's handler until exec: it must not kill its siblings.
std::atomic<pid_t> g_owner{0};

void on_termination(int sig) {
  if (::getpid() == g_owner.load()) {
    for (auto& child : g_children)
      if (pid_t pid = child.load(); pid > 0) ::kill(pid, SIGKILL);
    for (auto& slot : g_temps)
      if (slot.state.load() == 2) ::unlink(slot.path);
  }
  // Die of the signal itself, so that the caller sees it (a shell loop stops on Ctrl-C).
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// Digits after `marker` at the start of `rest` (one '.' or '-' allowed before them), then the
// end, '.' or '-'.
pid_t pid_at(std::string_view rest, std::string_view marker) {
  if (rest.substr(0, marker.size()) != marker) return -1;
  rest.remove_prefix(marker.size());
  if (!rest.empty() && (rest[0] == '.' || rest[0] == '-')) rest.remove_prefix(1);
  std::size_t n = 0;
  long pid = 0;
  while (n < rest.size() && n < 10 && rest[n] >= '0' && rest[n] <= '9') pid = pid * 10 + (rest[n++] - '0');
  if (n == 0 || (n < rest.size() && rest[n] != '.' && rest[n] != '-')) return -1;
  return pid > 0 && pid <= INT_MAX ? pid_t(pid) : -1;
}

}  // namespace

void install_termination_handlers() {
  g_owner = ::getpid();
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = on_termination;
    ::sigemptyset(&action.sa_mask);
    for (int other : {SIGINT, SIGTERM, SIGHUP}) ::sigaddset(&action.sa_mask, other);
    action.sa_flags = SA_RESTART;
    ::sigaction(sig, &action, nullptr);
  }
}

void track_child(pid_t pid) {
  for (auto& child : g_children) {
    pid_t expected = 0;
    if (child.compare_exchange_strong(expected, pid)) return;
  }
}

void untrack_child(pid_t pid) {
  for (auto& child : g_children) {
    pid_t expected = pid;
    if (child.compare_exchange_strong(expected, 0)) return;
  }
}

TempFile::TempFile(fs::path final_path) : final_(std::move(final_path)) {
  static std::atomic<unsigned> counter{0};
  temp_ = final_;
  temp_ += fmt::format(".tmp{}.{}", ::getpid(), counter++);
  std::error_code error;
  std::string absolute = fs::absolute(temp_, error).string();
  if (error || absolute.size() >= PATH_MAX) return;  // not tracked: a later run sweeps it
  for (int i = 0; i < kTempSlots; ++i) {
    int expected = 0;
    if (!g_temps[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_temps[i].path, absolute.c_str(), absolute.size() + 1);
    g_temps[i].state = 2;
    slot_ = i;
    return;
  }
}

TempFile::~TempFile() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove(temp_, ignored);
  }
  if (slot_ >= 0) g_temps[slot_].state = 0;
}

void TempFile::commit(std::error_code& error) {
  fs::rename(temp_, final_, error);
  if (!error) committed_ = true;
}

void TempFile::commit() {
  std::error_code error;
  commit(error);
  if (error) throw fs::filesystem_error("cannot move the finished file into place", temp_, final_, error);
}

bool process_is_dead(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

pid_t leftover_pid(std::string_view name, std::string_view marker) {
  auto at = name.rfind(marker);
  return at == std::string_view::npos ? -1 : pid_at(name.substr(at), marker);
}

void remove_stale_temps(const fs::path& final_path) {
  fs::path dir = final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
  const std::string name = final_path.filename().string();
  std::vector<fs::path> stale;  // removed after the listing, not while iterating over it
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::string entry = it->path().filename().string();
    // "<name>.tmp<pid>…", and the hidden ".<name>.tmp-<pid>-<n>" image temps of older versions.
    for (const std::string& prefix : {name, "." + name}) {
      if (entry.size() <= prefix.size() || entry.compare(0, prefix.size(), prefix) != 0) continue;
      pid_t pid = pid_at(std::string_view(entry).substr(prefix.size()), ".tmp");
      std::error_code ignored;
      if (pid > 0 && process_is_dead(pid) && !it->is_directory(ignored)) stale.push_back(it->path());
      break;
    }
  }
  for (auto& path : stale) fs::remove(path, error);
}

int remove_stale_leftovers(const fs::path& dir, std::string_view marker) {
  std::vector<fs::path> stale;
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    pid_t pid = leftover_pid(it->path().filename().string(), marker);
    if (pid > 0 && process_is_dead(pid)) stale.push_back(it->path());
  }
  int removed = 0;
  for (auto& path : stale) removed += fs::remove_all(path, error) > 0 ? 1 : 0;
  return removed;
}

}  // namespace shadelab
