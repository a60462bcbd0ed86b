#include "process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "shadelab/lifecycle.hpp"

extern char** environ;

namespace shadelab::report {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::string> merged_environment(const std::vector<std::string>& extra_env) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    std::string entry = *e;
    std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& extra : extra_env)
      if (extra.substr(0, extra.find('=')) == name) replaced = true;
    if (!replaced) env.push_back(entry);
  }
  env.insert(env.end(), extra_env.begin(), extra_env.end());
  return env;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (auto& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers;
}

// fork + exec rather than posix_spawn: the child must ask for SIGTERM when its parent dies
// (PR_SET_PDEATHSIG), so a killed `shadelab report` never leaves an Xvfb or a plotter behind.
// Between fork and exec only async-signal-safe calls are made (the grader may run threads).
pid_t spawn(std::vector<std::string> argv, std::vector<std::string> env, int log_fd, int keep_fd,
            int keep_fd_as) {
  auto argv_c = c_strings(argv);
  auto env_c = c_strings(env);
  const pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);
    setpgid(0, 0);  // its own group: a terminal's Ctrl-C reaches the report, which cleans up
    int null_fd = open("/dev/null", O_RDONLY);
    if (null_fd >= 0) dup2(null_fd, 0);
    if (log_fd >= 0) {
      dup2(log_fd, 1);
      dup2(log_fd, 2);
    }
    if (keep_fd >= 0) dup2(keep_fd, keep_fd_as);  // dup2 clears FD_CLOEXEC on the copy
    execve(argv_c[0], argv_c.data(), env_c.data());
    _exit(127);
  }
  track_child(pid);  // a SIGINT/SIGTERM of the report kills it at once
  return pid;
}

ChildExit decode(int status) {
  ChildExit exit;
  if (WIFSIGNALED(status)) {
    exit.signalled = true;
    exit.code = WTERMSIG(status);
  } else if (WIFEXITED(status)) {
    exit.code = WEXITSTATUS(status);
  }
  return exit;
}

// Waits for `pid` up to `timeout_s`; returns nullopt-like timed_out when still running.
ChildExit wait_for(pid_t pid, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (true) {
    pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      untrack_child(pid);
      return decode(status);
    }
    if (done < 0 && errno != EINTR) {
      untrack_child(pid);
      return ChildExit{false, false, -1};
    }
    if (Clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  untrack_child(pid);
  ChildExit exit;
  exit.timed_out = true;
  return exit;
}

}  // namespace

std::string ChildExit::describe(double timeout_s) const {
  if (timed_out) return "timed out after " + std::to_string(int(timeout_s)) + " s";
  if (signalled) return "killed by signal " + std::to_string(code) + " (" + strsignal(code) + ")";
  if (code == 127) return "could not be started (exit code 127)";
  return "exit code " + std::to_string(code);
}

ChildExit run_child(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env,
                    const std::filesystem::path& log_file, double timeout_s) {
  int log_fd = open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log_fd < 0) throw std::runtime_error("cannot open " + log_file.string() + ": " + std::strerror(errno));
  pid_t pid;
  try {
    pid = spawn(argv, merged_environment(extra_env), log_fd, -1, -1);
  } catch (...) {
    close(log_fd);
    throw;
  }
  close(log_fd);
  return wait_for(pid, timeout_s);
}

std::filesystem::path find_in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    std::filesystem::path candidate = std::filesystem::path(dirs.substr(start, end - start)) / name;
    if (!candidate.parent_path().empty() && access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return {};
}

XvfbServer::XvfbServer(const std::filesystem::path& xvfb, const std::filesystem::path& log_file,
                       double timeout_s) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
  int log_fd = open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  // -displayfd: Xvfb picks a free display number itself and writes it once it accepts
  // connections, which avoids racing other servers over /tmp/.X<N>-lock files.
  std::vector<std::string> argv = {xvfb.string(), "-displayfd", "3", "-screen", "0", "1280x1024x24",
                                   "-nolisten", "tcp", "-noreset"};
  try {
    pid_ = spawn(argv, merged_environment({}), log_fd, fds[1], 3);
  } catch (...) {
    close(fds[0]);
    close(fds[1]);
    if (log_fd >= 0) close(log_fd);
    throw;
  }
  close(fds[1]);
  if (log_fd >= 0) close(log_fd);

  std::string text;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (text.find('\n') == std::string::npos) {
    int left_ms = int(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count());
    if (left_ms <= 0) break;
    pollfd p{fds[0], POLLIN, 0};
    int ready = poll(&p, 1, left_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) break;
    char buffer[64];
    ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n <= 0) break;  // EOF: Xvfb exited
    text.append(buffer, std::size_t(n));
  }
  close(fds[0]);
  if (text.find('\n') == std::string::npos || text.empty()) {
    ChildExit exit = wait_for(pid_, 0.5);
    pid_ = -1;
    throw std::runtime_error("Xvfb did not start (" + exit.describe(timeout_s) + "; see " + log_file.string() + ")");
  }
  display_ = ":" + text.substr(0, text.find('\n'));
}

XvfbServer::~XvfbServer() {
  if (pid_ <= 0) return;
  kill(pid_, SIGTERM);
  ChildExit exit = wait_for(pid_, 3.0);  // SIGKILLs it when it lingers
  (void)exit;
}

}  // namespace shadelab::report
