// Assembling GLSL from glue + exercise files with a confined #include and #line framing, and
// mapping driver messages back to the student's file and line.
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace shadelab {

// Where the glue's includes may resolve. Exercise files are never inlined into the glue: each
// one is its own shader object (assemble_exercise) linked with it, so a student's macros and
// #line directives cannot reach another file. An `#include "x"` naming an exercise file is
// replaced by that exercise's declarations (its prototypes, from lab.toml's `signature`); other
// includes resolve in `lab_dir`; `..`, absolute paths and anything outside `allowed_roots` are refused.
struct IncludeContext {
  std::filesystem::path lab_dir;
  std::map<std::string, std::string> exercise_declarations;  // exercise file name -> "T f(...);\n..."
  std::vector<std::filesystem::path> allowed_roots;   // folders files may come from (default: lab_dir)
  std::filesystem::path display_base;                 // paths in messages are relative to this
  int max_depth = 16;
};

// A GLSL file as the compiler sees it, for cache keys: each comment replaced by one space (its
// newlines kept, so every line keeps its number), trailing blanks of each line and blank lines at
// the end dropped. Two files with the same result compile to the same program (a comment edit
// renders nothing again). nullopt when a `//` comment ends in a backslash: a line continuation
// would make it reach the next line.
std::optional<std::string> code_without_comments(const std::string& source);

// One assembled shader object: the text given to the driver and the file behind each #line id.
struct AssembledSource {
  std::string text;
  std::vector<std::filesystem::path> files;   // index = the source-string number used in #line
  std::vector<std::string> display_names;     // same index: path relative to display_base
  std::vector<std::vector<std::string>> lines;// same index: the file's lines, for excerpts
  std::vector<bool> confidential;             // same index: instructor text, never quoted
  std::vector<std::string> exercises_used;    // glue only: exercise files its #includes name
};

// One exercise file compiled as its own shader object.
struct ExerciseUnit {
  std::filesystem::path file;                 // the file to compile (submission, reference or variant)
  std::filesystem::path root;                 // it and everything it includes must stay inside
  bool confidential = false;                  // instructor file: no line of it is ever shown
  std::string version_line;                   // the glue's `#version ...` line
  std::string stage;                          // "vertex" or "fragment": the glue that includes it
  std::vector<std::filesystem::path> shared_declarations;  // lab files prepended (types only)
  std::string other_declarations;             // prototypes of the other exercises it may call
  std::vector<std::string> exercise_file_names;  // names it may not #include (they are linked)
  std::filesystem::path display_base;
  int max_depth = 16;
};

// Reads `main_file` (a glue shader; must start with #version), injects `defines` (name → value
// text) right after #version, inlines #include "x" recursively framing each file with
// `#line <id*100000+1> <id>` and `#line <parent id*100000+n> <parent id>` after it (the id rides in
// the line number too, because Mesa drops it from most messages; the glue, id 0, keeps its own
// numbers). Throws InputError naming the including file and line for a missing file, a cycle, an
// escape or a too-deep nesting.
AssembledSource assemble_shader(const std::filesystem::path& main_file, const IncludeContext& context,
                                const std::map<std::string, std::string>& defines = {});

// Assembles one exercise file as a shader object: `#version`, `defines`, the lab's shared
// declarations, the other exercises' prototypes, then the file (id 0, its own line numbers) with
// its includes, which resolve only in its own folder. Throws InputError as assemble_shader does;
// an error located in a confidential file names the file and line but never quotes it.
AssembledSource assemble_exercise(const ExerciseUnit& unit, const std::map<std::string, std::string>& defines = {});

// One compiler message mapped back to a file.
struct Diagnostic {
  std::string file;        // display name, e.g. "student/parallax/normal_map.glsl"
  int line = 0;            // 1-based, 0 = unknown
  std::string severity;    // "error" or "warning"
  std::string message;     // the driver's text without its location prefix
  std::string source_line; // the offending line's text, if known and not confidential
  int excerpt_first = 0;   // first line number of `excerpt`
  std::vector<std::string> excerpt;  // the lines around `line` (not confidential files only)
  bool instructor_code = false;      // located in a confidential (instructor) file: no text shown
  // "file:line: error: message\n    <source line>"
  std::string format() const;
};

// Parses a Mesa/NVIDIA-style info log ("0:12(5): error: ...", "0(12) : error ...") into
// diagnostics, mapping source-string numbers through `source`.
std::vector<Diagnostic> map_diagnostics(const std::string& info_log, const AssembledSource& source);

}  // namespace shadelab
