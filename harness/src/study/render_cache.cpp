#include "study/render_cache.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <mutex>
#include <set>
#include <thread>

#include "shadelab/lifecycle.hpp"
#include "shadelab/study.hpp"
#include "shadelab/util.hpp"

namespace shadelab {
namespace fs = std::filesystem;

namespace {
constexpr std::uint32_t kMagic = 0x53484c31;  // "SHL1"
// Bump when the renderer's output changes for the same inputs.
constexpr const char* kRendererVersion = "renderer-2";
}  // namespace

std::string content_fingerprint(const std::vector<fs::path>& folders) { return RenderCache({}).fingerprint(folders); }

std::string RenderCache::fingerprint(const std::vector<fs::path>& folders) const {
  std::uint64_t h = fnv1a(kRendererVersion);
  for (auto& folder : folders) {
    if (!fs::is_directory(folder)) continue;
    std::vector<fs::path> files, links;
    // A link that cannot be followed (a loop, a dangling target) is hashed by where it points:
    // it is the student's to explain in a verdict, not a reason to stop grading.
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      std::error_code status_error;
      if (it->is_regular_file(status_error)) files.push_back(it->path());
      else if (status_error && it->is_symlink(status_error)) links.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    std::sort(links.begin(), links.end());
    for (auto& f : files) {
      std::ifstream in(f, std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      h = fnv1a(fs::relative(f, folder).string(), h);
      h = fnv1a(ss.str(), h);
    }
    for (auto& l : links) {
      h = fnv1a("link:" + l.lexically_relative(folder).string(), h);  // relative() would follow the loop
      h = fnv1a(fs::read_symlink(l, ec).string(), h);
    }
  }
  return fmt::format("{:016x}", h);
}

std::string RenderCache::key(const std::string& fp, const std::string& job) const {
  return fmt::format("{:016x}{:016x}", fnv1a(fp + job), fnv1a(job + fp, 0x84222325cbf29ce4ull));
}

bool RenderCache::has(const std::string& key) const {
  std::error_code ec;
  return std::filesystem::exists(dir_ / (key + ".bin"), ec);
}

bool RenderCache::has_failure(const std::string& key) const {
  std::error_code ec;
  return std::filesystem::exists(dir_ / (key + ".json"), ec);
}

bool RenderCache::load(const std::string& key, Image& image) const {
  std::ifstream in(dir_ / (key + ".bin"), std::ios::binary);
  if (!in) return false;
  std::uint32_t magic = 0;
  std::int32_t w = 0, h = 0, c = 0;
  in.read(reinterpret_cast<char*>(&magic), 4);
  in.read(reinterpret_cast<char*>(&w), 4);
  in.read(reinterpret_cast<char*>(&h), 4);
  in.read(reinterpret_cast<char*>(&c), 4);
  if (!in || magic != kMagic || w <= 0 || h <= 0 || c <= 0 || w > 8192 || h > 8192 || c > 4) return false;
  Image img(w, h, c);
  in.read(reinterpret_cast<char*>(img.pixels.data()), std::streamsize(img.pixels.size() * sizeof(float)));
  if (!in) return false;
  image = std::move(img);
  return true;
}

void RenderCache::store(const std::string& key, const Image& image) const {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  {
    // Once per folder and process: the temp files of runs killed while storing.
    static std::mutex mutex;
    static std::set<fs::path> swept;
    std::lock_guard lock(mutex);
    if (swept.insert(dir_).second) remove_stale_leftovers(dir_, ".tmp");
  }
  // pid and counter: two submissions graded side by side may store the same reference render.
  TempFile tmp(dir_ / (key + ".bin"));
  {
    std::ofstream out(tmp.path(), std::ios::binary);
    if (!out) return;
    std::int32_t w = image.width, h = image.height, c = image.channels;
    out.write(reinterpret_cast<const char*>(&kMagic), 4);
    out.write(reinterpret_cast<const char*>(&w), 4);
    out.write(reinterpret_cast<const char*>(&h), 4);
    out.write(reinterpret_cast<const char*>(&c), 4);
    out.write(reinterpret_cast<const char*>(image.pixels.data()), std::streamsize(image.pixels.size() * sizeof(float)));
    out.close();
    if (!out) return;
  }
  tmp.commit(ec);
}

bool RenderCache::load_failure(const std::string& key, nlohmann::json& result) const {
  std::ifstream in(dir_ / (key + ".json"), std::ios::binary);
  if (!in) return false;
  result = nlohmann::json::parse(in, nullptr, false);
  return !result.is_discarded() && result.is_object();
}

void RenderCache::store_failure(const std::string& key, const nlohmann::json& result) const {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  try {
    write_json_atomically(dir_ / (key + ".json"), result);
  } catch (const std::exception&) {
    // A cache that cannot be written only costs a render next time.
  }
}

}  // namespace shadelab
