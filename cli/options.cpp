#include "options.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "shadelab/error.hpp"
#include "shadelab/gl_platform.hpp"
#include "shadelab/grade.hpp"
#include "shadelab/text.hpp"

namespace shadelab::cli {
namespace fs = std::filesystem;

namespace {

// The whole text as a number, or false ("1x", "" and "nan" are not numbers here).
bool parse_double(const std::string& text, double& value) {
  try {
    std::size_t used = 0;
    value = std::stod(text, &used);
    return used == text.size();
  } catch (const std::exception&) {
    return false;
  }
}

bool parse_unsigned(const std::string& text, unsigned long long& value) {
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  value = std::strtoull(text.c_str(), nullptr, 10);
  return errno == 0;
}

// `p` absolute, with links resolved as far as the path exists: the same file has one name.
fs::path real(const fs::path& p) {
  std::error_code ec;
  fs::path out = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? fs::absolute(p).lexically_normal() : out;
}

bool inside(const fs::path& p, const fs::path& folder) {
  auto [f, q] = std::mismatch(folder.begin(), folder.end(), p.begin(), p.end());
  return f == folder.end() || (std::next(f) == folder.end() && f->empty());
}

// Creates and removes a file in `folder`: the one honest test of "can I write here" (access()
// says yes to root on a read-only or virtual file system).
std::string cannot_write_in(const fs::path& folder) {
  fs::path probe = folder / fmt::format(".shadelab-write-test-{}", ::getpid());
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return {};
}

}  // namespace

CLI::Validator seconds_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        if (!parse_double(text, v) || !std::isfinite(v) || v <= 0 || v > 86400)
          return fmt::format("'{}' must be a number of seconds > 0 and at most 86400 (a day), e.g. 10", text);
        return {};
      },
      "SECONDS");
}

CLI::Validator unsigned_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        unsigned long long v = 0;
        if (!parse_unsigned(text, v)) return fmt::format("'{}' must be a whole number >= 0, e.g. 1", text);
        return {};
      },
      "N");
}

CLI::Validator memory_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        unsigned long long v = 0;
        std::size_t floor = worker_memory_floor_mb();
        if (!parse_unsigned(text, v) || v > (1ull << 30))
          return fmt::format("'{}' must be a whole number of megabytes, e.g. 4096", text);
        if (v < floor)
          return fmt::format("{} MB is below {} MB, the least the render worker needs on this machine ({} MB + {} MB "
                             "per llvmpipe thread); give at least {}",
                             v, floor, kWorkerMemoryBaseMb, kWorkerMemoryPerThreadMb, floor);
        return {};
      },
      "MB");
}

CLI::Validator lab_name_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() || text == "." || text == ".." || text.find_first_of("/\\") != std::string::npos)
          return fmt::format("'{}' is not a lab name: give the name of a folder of labs/ (e.g. parallax), not a path",
                             printable(text));
        return {};
      },
      "LAB");
}

CLI::Validator size_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        unsigned long long v = 0;
        if (!parse_unsigned(text, v) || v < 1 || v > 4096)
          return fmt::format("'{}' must be a whole number of pixels from 1 to 4096 (the limit lab.toml's resolution "
                             "uses, within the driver's texture and renderbuffer limits)",
                             text);
        return {};
      },
      "PIXELS");
}

void check_outputs(const std::vector<Output>& outputs, const std::vector<fs::path>& inputs) {
  std::vector<fs::path> real_inputs;
  for (auto& i : inputs)
    if (!i.empty()) real_inputs.push_back(real(i));
  std::vector<std::pair<fs::path, std::string>> seen;
  for (const Output& o : outputs) {
    if (o.path.empty()) continue;
    auto refuse = [&](const std::string& why) {
      throw InputError(fmt::format("{} {}: {}", o.flag, printable(o.path), why));
    };
    fs::path target = real(o.path);
    std::error_code ec;
    fs::file_status st = fs::status(target, ec);
    if (o.folder && fs::exists(st) && !fs::is_directory(st))
      refuse("is an existing file; give a folder (it is created if missing)");
    if (!o.folder && fs::is_directory(st)) refuse("is an existing folder; give a file name inside it");
    if (!o.folder && fs::exists(st) && !fs::is_regular_file(st))
      refuse("is not a regular file (a device, a pipe?); give a file path");
    // The nearest folder that exists is where the output (or its parent folders) will be created.
    fs::path existing = o.folder ? target : target.parent_path();
    while (!fs::exists(fs::status(existing, ec)) && existing.has_relative_path()) existing = existing.parent_path();
    if (!fs::is_directory(fs::status(existing, ec)))
      refuse(fmt::format("{} is a file, not a folder, so nothing can be written under it", existing.string()));
    if (std::string why = cannot_write_in(existing); !why.empty())
      refuse(fmt::format("cannot write in {} ({}); give a writable place", existing.string(), why));
    for (auto& in : real_inputs)
      if (inside(target, in))
        refuse(fmt::format("lies in {}, an input of this run; write outputs elsewhere (an input is never overwritten)",
                           in.string()));
    for (auto& [path, flag] : seen)
      if (path == target) refuse(fmt::format("is also the path of {}; give each output its own path", flag));
    seen.emplace_back(target, o.flag);
  }
}

std::filesystem::path lab_submission_dir(const std::string& submission, const std::string& lab) {
  if (submission.empty()) return {};
  const std::filesystem::path dir = std::filesystem::absolute(std::filesystem::path(submission) / lab).lexically_normal();
  if (!std::filesystem::is_directory(dir))
    throw InputError("no such submission folder (--submission DIR holds one folder per lab)", dir);
  return dir;
}

void add_lang_option(CLI::App* verb, std::string& lang) {
  verb->add_option("--lang", lang,
                   "language of the student-facing text (titles, hints, check messages): en or fr; default: each "
                   "lab's [lab] lang")
      ->check(CLI::IsMember({"en", "fr"}));
}

void require_declared(const std::string& option, const std::string& table, const std::vector<std::string>& asked,
                      const std::vector<std::string>& declared, const std::string& lab_name,
                      const std::filesystem::path& lab_toml) {
  for (const std::string& name : asked)
    if (std::find(declared.begin(), declared.end(), name) == declared.end())
      throw InputError(fmt::format("{} {}: lab {} has no such [[{}]] (it has: {})", option, name, lab_name, table,
                                   fmt::join(declared, ", ")),
                       lab_toml);
}

void add_backend_option(CLI::App* verb, std::string& backend) {
  verb->add_option("--backend", backend,
                   fmt::format("GL platform of the renders: {} (default osmesa; egl for a GPU, or for Mesa >= 25.1, "
                               "which has no OSMesa)",
                               fmt::join(offscreen_backends(), ", ")))
      ->check(CLI::IsMember(offscreen_backends()));
}

}  // namespace shadelab::cli
