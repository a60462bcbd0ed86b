// Option values and output paths checked before any work starts, so a typo costs no grading
// time and a bad flag is exit 2 naming the flag and the fix.
#pragma once
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::cli {

// Seconds, finite, > 0 and at most a day (--timeout).
CLI::Validator seconds_validator();
// A whole number >= 0 written without a sign: "-1" is an error, not 2^64 - 1 (--seed, --jobs).
CLI::Validator unsigned_validator();
// Megabytes, at least worker_memory_floor_mb() (--memory-mb).
CLI::Validator memory_validator();
// A lab name (a folder of labs/), not a path (--lab, render's LAB).
CLI::Validator lab_name_validator();
// A render size in pixels: 1 to 4096, the bound lab.toml's resolution uses (--size).
CLI::Validator size_validator();

// --backend osmesa|egl: the GL platform of the render workers (grade, render, report, bench,
// stress). One option so every verb spells and checks it alike.
void add_backend_option(CLI::App* verb, std::string& backend);
// --lang en|fr: the language of student-facing text (grade, report, view); "" = each lab's [lab] lang.
void add_lang_option(CLI::App* verb, std::string& lang);

// --submission DIR of a one-lab verb (bench, stress): DIR/<lab>, absolute; empty when DIR is.
// Throws InputError when that folder is missing.
std::filesystem::path lab_submission_dir(const std::string& submission, const std::string& lab);

// A study verb's NAME selection (bench --bench, stress --stress): each asked name must be one the
// lab declares in its [[TABLE]] entries; else InputError at lab.toml listing the declared ones.
void require_declared(const std::string& option, const std::string& table, const std::vector<std::string>& asked,
                      const std::vector<std::string>& declared, const std::string& lab_name,
                      const std::filesystem::path& lab_toml);

// One output of a verb: the flag that named it, the path, and whether it is a folder.
struct Output {
  std::string flag;
  std::string path;   // empty = not asked for
  bool folder = false;
};

// Throws InputError naming the flag when an output cannot be written as asked: an existing
// folder where a file goes (or a file where a folder goes), a path under a regular file, a place
// this process cannot write, a path inside one of `inputs` (the submission, labs/, reference/,
// a class folder: writing there would overwrite or change what is graded), or two outputs on one path.
void check_outputs(const std::vector<Output>& outputs, const std::vector<std::filesystem::path>& inputs);

}  // namespace shadelab::cli
