// One reader per lab.toml table (private to the lab module). load_lab calls them in an order
// where everything a table refers to is already read: draws before what names a program,
// views before checks, exercises before variants, the glue's uniforms before any uniform name.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "lab/table_reader.hpp"
#include "shadelab/lab.hpp"

namespace shadelab::lab_detail {

// read_scene.cpp
// [lab]; `lang` (--lang) overrides its lang.
void read_lab_table(TableReader& top, Lab& lab, std::optional<Lang> lang);
void read_light(TableReader& top, Lab& lab);            // [light]
void read_uniforms(TableReader& top, Lab& lab);         // [uniforms]
void read_meshes(TableReader& top, Lab& lab);           // [meshes.<name>]
void read_textures(TableReader& top, Lab& lab);         // [textures.<name>]
void read_draws(TableReader& top, Lab& lab);            // [[draws]]
// read_views.cpp
void read_views(TableReader& top, Lab& lab);            // [views.<name>]
void read_random_views(TableReader& top, Lab& lab);     // [random_views]
// read_grading.cpp
void read_exercises(TableReader& top, Lab& lab);        // [[exercises]]
void read_variants(TableReader& top, Lab& lab);         // [[variants]]
void read_checks(TableReader& top, Lab& lab);           // [[checks]]
void read_mistakes(TableReader& top, Lab& lab);         // [[mistakes]] (after the checks they name)
// read_studies.cpp
void read_showcases(TableReader& top, Lab& lab);        // [[showcase]]
void read_sweeps(TableReader& top, Lab& lab);           // [[sweeps]]

// glue_uniforms.cpp: fills lab.glue_uniforms from the draws' shader files.
void scan_glue_uniforms(Lab& lab);
// uniform_names.cpp: the uniforms the renderer sets itself (camera, model, light, resolution).
const std::set<std::string>& harness_uniforms();

// Shared checks (lab.cpp).
// A path named in lab.toml must stay inside the lab folder and exist.
std::filesystem::path lab_path(TableReader& r, const std::filesystem::path& lab_dir, const std::string& key,
                               bool required);
// [width, height], integers from 1 to 4096.
std::array<int, 2> read_resolution(TableReader& r, std::array<int, 2> fallback);
// Uniform values: a number, a boolean or an array of 2 to 4 numbers, all finite.
void check_scalar_json(TableReader& r, const std::string& key, const nlohmann::json& values);
// A perspective needs 0 < fov < 180 degrees.
void check_fov(TableReader& r, float fov_deg);
// `name` must be a [views.<name>] / a [[draws]] program / a [[variants]] name.
void check_view(const Lab& lab, TableReader& r, const std::string& key, const std::string& name);
void check_program(const Lab& lab, TableReader& r, const std::string& key, const std::string& program);
void check_variants(const Lab& lab, TableReader& r, const std::string& key, const std::vector<std::string>& names);

// uniform_names.cpp: every key of `values` (a table of uniform values given in `r` under `key`)
// must be a uniform `program` can be given ("" = any program of the lab); located at the key.
void check_uniform_keys(const Lab& lab, const TableReader& r, const std::string& key, const toml::table& values,
                        const std::string& program);
// One name, located at `line` of lab.toml; `extra` are further valid names (a sweep's view axes).
void check_uniform_name_at(const Lab& lab, const std::string& name, const std::string& program,
                           const std::string& origin, int line, const std::vector<std::string>& extra = {});

// Student-facing text (a title, a hint, a mistake's text): a plain string, or a table of the
// lab's languages { en = "…", fr = "…" } (labs/SCHEMA.md). Returns it in lab.lang (the lab's own
// first language when the table lacks lab.lang); a plain string in a lab of several languages is
// kept, and listed in lab.untranslated. An unknown code, a missing language or an empty text fail
// at their line.
// '"en", "fr"': the lab's languages, for messages.
std::string lab_language_list(const Lab& lab);
std::string lab_text(TableReader& r, Lab& lab, const std::string& key, std::string fallback = {},
                     bool required = false);

}  // namespace shadelab::lab_detail
