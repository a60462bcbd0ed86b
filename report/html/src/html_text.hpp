// Small text helpers for the HTML writer: escaping, base64 data URIs, identifiers, numbers.
#pragma once
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace shadelab::report {

// shadelab::escape_markup: control bytes and invalid UTF-8 made printable, then &, <, >, " and '
// as entities: safe in text and in quoted attributes.
std::string escape_html(std::string_view text);
// RFC 4648 base64 (hand-written: the project's dependencies have no base64 encoder).
std::string base64(std::string_view bytes);
// [A-Za-z0-9_-] kept, anything else becomes '-': for ids and file names.
std::string slug(std::string_view text);
// 64-bit FNV-1a, stable across runs and compilers (std::hash is not): names cached plot files.
std::uint64_t fnv1a(std::string_view bytes);
// The whole file as bytes; empty optional-like: returns false when it cannot be read.
bool read_file(const std::filesystem::path& path, std::string& bytes);
// Writes text through a temp file in the same folder + rename.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);
// PNG width and height from the IHDR chunk; false when `bytes` is not a PNG.
bool png_size(const std::string& bytes, int& width, int& height);

// Tolerant JSON access: the grade schema may gain or lose optional keys.
std::string json_string(const nlohmann::json& object, const char* key, const std::string& fallback = {});
double json_number(const nlohmann::json& object, const char* key, double fallback = 0.0);
// "7.5", "12", "0.0423": at most `digits` decimals, trailing zeros dropped.
std::string format_number(double value, int digits = 2);

}  // namespace shadelab::report
