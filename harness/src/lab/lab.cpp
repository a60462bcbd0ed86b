// lab.toml → Lab: parse the file, then one reader per table (readers.hpp). Every table is read
// through TableReader, which reports each key it was not asked for with its file and line.
#include "shadelab/lab.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "lab/read_bench.hpp"
#include "lab/readers.hpp"
#include "shadelab/error.hpp"

namespace shadelab {
namespace fs = std::filesystem;

namespace lab_detail {

fs::path lab_path(TableReader& reader, const fs::path& lab_dir, const std::string& key, bool required) {
  std::string text = reader.str(key, {}, required);
  if (text.empty()) return {};
  fs::path p(text);
  if (p.is_absolute() || std::any_of(p.begin(), p.end(), [](const fs::path& c) { return c == ".."; }))
    reader.fail(key, fmt::format("'{}' must be a path inside the lab folder (no '..', not absolute)", text));
  fs::path full = lab_dir / p;
  if (!fs::exists(full)) reader.fail(key, fmt::format("file '{}' does not exist in {}", text, lab_dir.string()));
  return full;
}

std::array<int, 2> read_resolution(TableReader& r, std::array<int, 2> fallback) {
  auto res = r.numbers("resolution", 2, 2, {double(fallback[0]), double(fallback[1])});
  for (double v : res)
    if (v != std::floor(v) || v < 1 || v > 4096) r.fail("resolution", "must be two integers between 1 and 4096");
  return {int(res[0]), int(res[1])};
}

void check_scalar_json(TableReader& r, const std::string& key, const nlohmann::json& values) {
  for (auto& [name, value] : values.items()) {
    if (value.is_number_float() && !std::isfinite(value.get<double>()))
      r.fail(key, fmt::format("'{}' must be finite (no nan or inf)", name));
    if (value.is_array())
      for (auto& e : value)
        if (e.is_number_float() && !std::isfinite(e.get<double>()))
          r.fail(key, fmt::format("'{}' must hold finite numbers (no nan or inf)", name));
    bool ok = value.is_number() || value.is_boolean() ||
              (value.is_array() && value.size() >= 2 && value.size() <= 4 &&
               std::all_of(value.begin(), value.end(), [](auto& e) { return e.is_number(); }));
    if (!ok) r.fail(key, fmt::format("'{}' must be a number, a boolean or an array of 2 to 4 numbers", name));
  }
}

// 0 divides by zero, 180 and more flips the image.
void check_fov(TableReader& r, float fov_deg) {
  if (!(fov_deg > 0.0f && fov_deg < 180.0f))
    r.fail("fov", fmt::format("{} is outside (0, 180): give the vertical field of view in degrees, e.g. 45", fov_deg));
}

void check_view(const Lab& lab, TableReader& r, const std::string& key, const std::string& name) {
  if (lab.views.count(name)) return;
  std::vector<std::string> names;
  for (auto& [n, _] : lab.views) names.push_back(n);
  r.fail(key, fmt::format("no [views.{}] is defined{}", name, did_you_mean(name, names)));
}

void check_program(const Lab& lab, TableReader& r, const std::string& key, const std::string& program) {
  std::vector<std::string> programs;
  for (auto& d : lab.draws)
    if (std::find(programs.begin(), programs.end(), d.program) == programs.end()) programs.push_back(d.program);
  if (std::find(programs.begin(), programs.end(), program) == programs.end())
    r.fail(key, fmt::format("no [[draws]] has program = \"{}\"{}", program, did_you_mean(program, programs)));
}

std::string lab_text(TableReader& r, Lab& lab, const std::string& key, std::string fallback, bool required) {
  const toml::node* n = r.node(key);
  if (!n) {
    if (required) r.fail(key, "is required");
    return fallback;
  }
  const std::string example = fmt::format("{} = {{ en = \"…\", fr = \"…\" }}", key);
  if (auto v = n->value_exact<std::string>()) {
    if (lab.languages.size() > 1)
      lab.untranslated.push_back(fmt::format("{}:{}: '{}' in {}", r.file().string(), r.line(key), key, r.where()));
    return *v;
  }
  const toml::table* t = n->as_table();
  if (!t) r.fail(key, fmt::format("must be a string or a table of languages, e.g. {}", example));
  std::map<Lang, std::string> texts;
  for (auto&& [code, value] : *t) {
    const std::string c(code.str());
    std::optional<Lang> l = parse_lang(c);
    if (!l)
      throw InputError(fmt::format("'{}' in '{}' of {} is not a language code: use one of {}", c, key, r.where(),
                                   lang_codes()),
                       r.file(), line_of(value));
    if (std::find(lab.languages.begin(), lab.languages.end(), *l) == lab.languages.end())
      throw InputError(fmt::format("'{}' in '{}' of {}: the lab's languages do not include {}; add it to [lab] "
                                   "languages or remove it",
                                   c, key, r.where(), c),
                       r.file(), line_of(value));
    auto text = value.value_exact<std::string>();
    if (!text || text->empty())
      throw InputError(fmt::format("'{}.{}' in {} must be a non-empty string", key, c, r.where()), r.file(),
                       line_of(value));
    texts[*l] = *text;
  }
  for (Lang l : lab.languages)
    if (!texts.count(l))
      throw InputError(fmt::format("'{}' in {} has no {} text: the lab declares languages = [{}]; write {}", key,
                                   r.where(), lang_code(l), lab_language_list(lab), example),
                       r.file(), r.line(key));
  auto it = texts.find(lab.lang);
  return it != texts.end() ? it->second : texts.at(lab.languages.front());
}

std::string lab_language_list(const Lab& lab) {
  std::string out;
  for (Lang l : lab.languages) out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", lang_code(l));
  return out;
}

void check_variants(const Lab& lab, TableReader& r, const std::string& key, const std::vector<std::string>& names) {
  std::vector<std::string> known;
  for (auto& v : lab.variants) known.push_back(v.name);
  for (auto& v : names)
    if (!lab.find_variant(v)) r.fail(key, fmt::format("no [[variants]] named '{}'{}", v, did_you_mean(v, known)));
}

}  // namespace lab_detail

std::string ExerciseSpec::declarations() const {
  std::string text;
  std::size_t begin = 0;
  while (begin < signature.size()) {
    std::size_t end = signature.find(';', begin);
    if (end == std::string::npos) end = signature.size();
    std::string one = signature.substr(begin, end - begin);
    const auto first = one.find_first_not_of(" \t"), last = one.find_last_not_of(" \t");
    if (first != std::string::npos) text += one.substr(first, last - first + 1) + ";\n";
    begin = end + 1;
  }
  return text;
}

const ExerciseSpec* Lab::find_exercise(const std::string& n) const {
  for (auto& e : exercises)
    if (e.name == n) return &e;
  return nullptr;
}
const VariantSpec* Lab::find_variant(const std::string& n) const {
  for (auto& v : variants)
    if (v.name == n) return &v;
  return nullptr;
}

Lab load_lab(const fs::path& lab_dir_in, std::optional<Lang> lang) {
  using namespace lab_detail;
  Lab lab;
  lab.dir = fs::absolute(lab_dir_in).lexically_normal();
  lab.toml_file = lab.dir / "lab.toml";
  const fs::path& file = lab.toml_file;
  if (!fs::exists(file))
    throw InputError(fmt::format("no lab.toml in '{}': a lab folder holds lab.toml, its glue shaders and README.md",
                                 lab_dir_in.string()),
                     file);
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("TOML syntax error: {}", e.description()), file,
                     static_cast<int>(e.source().begin.line));
  }
  TableReader top(root, file, "lab.toml");
  // A misspelt table first: "[lihgt]" should not surface as some later table's complaint.
  for (const char* table : {"description", "lab", "light", "uniforms", "meshes", "exercises", "draws", "textures",
                            "views", "random_views", "variants", "mistakes", "checks", "showcase", "sweeps", "bench",
                            "stress", "viewer"})  // [viewer] is read and checked by the viewer (viewer/config.cpp)
    top.node(table);
  top.finish();
  // The order matters: each table may refer to the tables read before it (readers.hpp).
  read_lab_table(top, lab, lang);
  read_light(top, lab);
  read_uniforms(top, lab);
  read_meshes(top, lab);
  read_exercises(top, lab);
  read_draws(top, lab);
  scan_glue_uniforms(lab);
  read_textures(top, lab);
  read_views(top, lab);
  read_random_views(top, lab);
  read_variants(top, lab);
  read_checks(top, lab);
  read_mistakes(top, lab);
  read_showcases(top, lab);
  read_sweeps(top, lab);
  read_bench_tables(root, lab);  // [[bench]] and [[stress]] (lab/read_bench.cpp)
  return lab;
}

std::vector<std::string> list_labs(const fs::path& labs_dir) {
  std::vector<std::string> out;
  if (!fs::is_directory(labs_dir)) return out;
  for (auto& e : fs::directory_iterator(labs_dir))
    if (e.is_directory() && fs::exists(e.path() / "lab.toml")) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace shadelab
