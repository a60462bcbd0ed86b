// On-disk cache of reference renders, keyed by the content of every file they depend on.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shadelab/image.hpp"

namespace shadelab {

class RenderCache {
public:
  explicit RenderCache(std::filesystem::path dir) : dir_(std::move(dir)) {}
  // Hash of the names and contents of every file under `folders` (the lab and reference folders).
  std::string fingerprint(const std::vector<std::filesystem::path>& folders) const;
  // Cache key of one render: the folders' fingerprint and the job's description.
  std::string key(const std::string& fingerprint, const std::string& job) const;
  // True and fills `image` when the key is cached and intact.
  bool load(const std::string& key, Image& image) const;
  // Whether load / load_failure may find the key (the file exists; not read).
  bool has(const std::string& key) const;
  bool has_failure(const std::string& key) const;
  // Stores atomically (temp file + rename); a failure to write only costs a later re-render.
  void store(const std::string& key, const Image& image) const;
  // A render that gave no image but is the same every time (a compile error): its result as
  // JSON beside the images ("<key>.json"); a failure to write only costs a later re-render.
  bool load_failure(const std::string& key, nlohmann::json& result) const;
  void store_failure(const std::string& key, const nlohmann::json& result) const;

private:
  std::filesystem::path dir_;
};

}  // namespace shadelab
