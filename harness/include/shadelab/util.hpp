// Small helpers every module shares, each defined once: a stable hash, atomic file writes, and
// names made safe for files and HTML ids. (Text made printable for any output: shadelab/text.hpp.)
#pragma once
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "shadelab/text.hpp"

namespace shadelab {

// 64-bit FNV-1a: cache keys, seeds and file names need stability across runs, compilers and
// platforms (std::hash has none) and spread, not cryptographic strength. Chain by passing `h`.
// The default basis is the one shadelab has always used (the standard 14695981039346656037
// less its last digit): random views are seeded with it, so it stays. The texture cache uses
// the standard basis, kFnv1aStandardBasis.
inline constexpr std::uint64_t kFnv1aBasis = 1469598103934665603ull;
inline constexpr std::uint64_t kFnv1aStandardBasis = 0xcbf29ce484222325ull;
inline std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = kFnv1aBasis) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

// Writes `text` to `path` atomically: a pid-named temp file in the same folder (removed on
// failure and by the SIGINT/SIGTERM handler; a killed earlier run's leftover is swept first),
// then rename. Creates the folder. Throws InputError naming the file.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);
// `value` as indented JSON, atomically; invalid UTF-8 in a string is replaced, never a failed write.
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& value);

// For HTML ids and page names: [A-Za-z0-9_-] kept, anything else becomes '-'; never empty ("x").
std::string slug(std::string_view text);
// For image file names: [A-Za-z0-9._-] kept, anything else becomes '_' ("random1@k=0.5" ->
// "random1_k_0.5"); the grade's image paths have always been spelled so.
std::string file_slug(std::string_view text);
// The key two names collide under on a case-insensitive disk once slugged: letters and digits
// lower-cased, anything else '-' ("Zoe" and "zoe", "x y" and "x-y" share one).
std::string collision_key(std::string_view text);

// The cache folder of a run: `chosen` (--cache), or ROOT/.shadelab-cache when none was given.
std::filesystem::path cache_folder(const std::filesystem::path& root, const std::filesystem::path& chosen);

// The time now as ISO 8601 UTC ("2026-12-25T12:30:00Z"): every JSON run record's "date".
std::string utc_now();

}  // namespace shadelab
