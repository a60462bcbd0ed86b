// Atomic writes and file-name slugs.
#include <fmt/format.h>

#include <cctype>
#include <ctime>
#include <fstream>

#include "shadelab/error.hpp"
#include "shadelab/lifecycle.hpp"
#include "shadelab/util.hpp"

namespace shadelab {
namespace fs = std::filesystem;

void write_text_atomically(const fs::path& path, const std::string& text) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec)
    throw InputError(fmt::format("cannot create the folder {}: {}", path.parent_path().string(), ec.message()), path);
  remove_stale_temps(path);  // what a killed earlier run left beside this output
  TempFile tmp(path);        // removed on failure, and by the SIGINT/SIGTERM handler
  {
    std::ofstream out(tmp.path(), std::ios::binary);
    if (!out) throw InputError("cannot write here (check the folder exists and is writable)", path);
    out << text;
    out.close();
    if (!out) throw InputError("write failed (disk full?)", path);
  }
  std::error_code error;
  tmp.commit(error);
  if (error) throw InputError(fmt::format("cannot move the finished file into place: {}", error.message()), path);
}

void write_json_atomically(const fs::path& path, const nlohmann::json& value) {
  write_text_atomically(path, value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

std::string slug(std::string_view text) {
  std::string out;
  for (char c : text) {
    bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    out += keep ? c : '-';
  }
  return out.empty() ? std::string("x") : out;
}

std::string file_slug(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return out;
}

std::string collision_key(std::string_view text) {
  std::string k;
  for (char c : text)
    k += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(static_cast<unsigned char>(c))) : '-';
  return k;
}

fs::path cache_folder(const fs::path& root, const fs::path& chosen) {
  return chosen.empty() ? root / ".shadelab-cache" : chosen;
}

std::string utc_now() {
  std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return date;
}

}  // namespace shadelab
