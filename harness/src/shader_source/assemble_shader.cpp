// assemble_shader: the #include inliner and its #line framing (which lines are directives:
// source_lines.hpp; where an #include may resolve: include_paths.hpp).
//
// GLSL has no #include, so we inline files ourselves, within one shader object: the glue and its
// lab helpers form one object, each exercise file (with the helpers of its own folder) another,
// and the renderer links them. Separate objects are the security boundary: a student's #define
// or #line cannot change how an instructor's file compiles or where its messages point. GLSL 330's `#line L S` takes an integer
// source-string number S (no file names) and makes the line after the directive line L of string
// S; every file therefore gets an integer id (0 = the glue). Mesa reports S = 0 for most errors,
// though (its parser's YYLLOC_DEFAULT resets `source`), so the id is encoded in the line number as
// well: line n of file id k is numbered k * source_line_stride + n, and map_diagnostics decodes it.
// The glue (id 0) keeps its own numbering. tests/shader_source/test_gl_compile.cpp checks
// all of this against the real Mesa compiler.
//
// Limits, on purpose: only `//` and `/* */` comments are understood (an #include inside a block
// comment is left alone); an #include inside `#if 0` is still resolved, because evaluating the
// preprocessor's conditions would mean writing a preprocessor.
#include "shadelab/error.hpp"
#include "shadelab/shader_source.hpp"
#include "shader_source/include_paths.hpp"
#include "shader_source/line_encoding.hpp"
#include "shader_source/source_lines.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <sstream>
#include <string_view>

namespace shadelab {
namespace fs = std::filesystem;

namespace {

using namespace shader_source_detail;

class Assembler {
public:
  explicit Assembler(const IncludeContext& context) : context_(context) {
    if (!context.display_base.empty()) display_base_ = normalized_folder(context.display_base);
    for (const auto& root : context.allowed_roots) rules_.allowed_roots.push_back(normalized_folder(root));
    // Fail closed but usable: with no roots given, only the lab folder is readable.
    if (rules_.allowed_roots.empty()) rules_.allowed_roots.push_back(normalized_folder(context.lab_dir));
    rules_.display = [this](const fs::path& f) { return display(f); };
  }

  // Exercise mode: every frame resolves in the unit's own folder, exercise names are refused.
  Assembler(const IncludeContext& context, const ExerciseUnit& unit) : context_(context), unit_(&unit) {
    if (!unit.display_base.empty()) display_base_ = normalized_folder(unit.display_base);
    rules_.allowed_roots.push_back(confined_root(unit.root));
    rules_.exercise_unit = true;
    rules_.student = !unit.confidential;
    rules_.display = [this](const fs::path& f) { return display(f); };
  }

  AssembledSource assemble_unit(const std::map<std::string, std::string>& defines) {
    const ExerciseUnit& unit = *unit_;
    std::error_code error;
    const fs::path file = fs::canonical(unit.file, error);
    const std::string shown = display(fs::absolute(unit.file).lexically_normal());
    if (error || !fs::is_regular_file(file))
      refuse({shown, 0}, error.value() == ELOOP ? "this file is a link loop; replace it with a real GLSL file"
                         : unit.confidential    ? "cannot open this instructor file; restore it (lab.toml names it)"
                                                : "cannot open this exercise file; create it (start from the template)");
    if (!is_inside(file, rules_.allowed_roots.front()))
      refuse({shown, 0}, "this file resolves outside its folder; submit real files, not links");
    if (!unit.confidential) refuse_hard_link(file, {shown, 0});
    const int id = add_file(file, read_lines(file, Location{shown, 0}), unit.confidential);
    if (!is_version_directive(unit.version_line))
      refuse({shown, 0}, "the glue shader has no #version line to compile this exercise with");
    emit(unit.version_line);
    // The stage in the text: one file compiled for two stages must not be two identical sources,
    // or Mesa's shader cache takes the second for the first (it skips the compile, reports
    // success, and the link fails: "linking with uncompiled/unspecialized shader").
    if (!unit.stage.empty()) emit(fmt::format("// shadelab: the {} shader's object of this exercise", unit.stage));
    emit_defines(defines, {shown, 0});
    for (const auto& declarations : unit.shared_declarations) {
      const fs::path path = fs::weakly_canonical(declarations, error);
      const int shared_id = add_file(path, read_lines(path, Location{display(path), 0}), false);
      emit(fmt::format("#line {} {}", encoded_line(shared_id, 1), shared_id));
      for (const auto& line : result_.lines[shared_id]) emit(line);
    }
    if (!unit.other_declarations.empty()) emit_generated("exercise signatures (lab.toml)", unit.other_declarations);
    emit(fmt::format("#line 1 {}", id));
    include_stack_.push_back({id, true});
    inline_lines(id, 0);
    include_stack_.pop_back();
    return std::move(result_);
  }

  AssembledSource assemble(const fs::path& main_file, const std::map<std::string, std::string>& defines) {
    std::error_code error;
    const fs::path main_path = fs::canonical(main_file, error);
    if (error || !fs::is_regular_file(main_path))
      throw InputError("cannot open this shader file; check the vertex/fragment names in lab.toml",
                       main_file);
    const int main_id = add_file(main_path, read_lines(main_path, Location{display(main_path), 0}), false);
    const std::vector<std::string> main_lines = result_.lines[main_id];

    // Only blank lines and // comments may come before #version (the driver rejects anything else).
    std::size_t version_index = 0;
    while (version_index < main_lines.size()) {
      const auto text = trim_left(main_lines[version_index]);
      if (!text.empty() && !text.starts_with("//")) break;
      ++version_index;
    }
    if (version_index == main_lines.size() || !is_version_directive(main_lines[version_index]))
      refuse({result_.display_names[main_id], static_cast<int>(version_index) + 1},
             "a shader must start with a #version line; add `#version 330 core` as its first line");

    for (std::size_t i = 0; i <= version_index; ++i) emit(main_lines[i]);
    emit_defines(defines, {result_.display_names[main_id], 0});
    if (!defines.empty()) emit(fmt::format("#line {} {}", version_index + 2, main_id));

    include_stack_.push_back({main_id, false});
    inline_lines(main_id, version_index + 1);
    include_stack_.pop_back();
    return std::move(result_);
  }

private:
  struct Frame {
    int id;
    bool is_exercise;  // exercise files resolve relative includes in their own folder
  };
  struct Resolved {
    fs::path path;
    bool is_exercise;
  };

  void emit(std::string_view line) {
    result_.text.append(line);
    result_.text.push_back('\n');
  }

  void emit_defines(const std::map<std::string, std::string>& defines, const Location& where) {
    for (const auto& [name, value] : defines) {
      if (!is_identifier(name) || value.find_first_of("\r\n") != std::string::npos)
        refuse(where, fmt::format("define `{}` = `{}` is not a GLSL identifier with a one-line value; fix the "
                                  "check's `defines` in lab.toml", name, value));
      emit(fmt::format("#define {} {}", name, value));
    }
  }

  // Text the harness writes (exercise prototypes), framed as a file of its own so a message in it
  // is located there and not in the student's or the glue's lines.
  void emit_generated(const std::string& what, const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream stream(text);
    for (std::string line; std::getline(stream, line);) lines.push_back(line);
    const fs::path pseudo = fs::path("<generated>") / what / std::to_string(result_.files.size());
    const int id = add_file(pseudo, lines, false, what);
    emit(fmt::format("#line {} {}", encoded_line(id, 1), id));
    for (const auto& line : lines) emit(line);
  }

  std::string display(const fs::path& file) const {
    if (display_base_.empty()) return file.generic_string();
    const fs::path relative = file.lexically_relative(display_base_);
    if (relative.empty() || *relative.begin() == "..") return file.generic_string();
    return relative.generic_string();
  }

  int add_file(const fs::path& canonical_path, std::vector<std::string> lines, bool confidential,
               std::string display_name = {}) {
    const auto known = std::find(result_.files.begin(), result_.files.end(), canonical_path);
    if (known != result_.files.end()) return static_cast<int>(known - result_.files.begin());
    if (result_.files.size() >= max_source_files)
      refuse({display(canonical_path), 0}, fmt::format("more than {} distinct included files; include fewer files",
                                                      max_source_files));
    result_.files.push_back(canonical_path);
    result_.display_names.push_back(display_name.empty() ? display(canonical_path) : std::move(display_name));
    result_.lines.push_back(std::move(lines));
    result_.confidential.push_back(confidential);
    return static_cast<int>(result_.files.size()) - 1;
  }

  std::string include_chain(const fs::path& last) const {
    std::string chain;
    for (const auto& frame : include_stack_) chain += result_.display_names[frame.id] + " -> ";
    return chain + display(last);
  }

  void inline_lines(int id, std::size_t first_index) {
    const std::vector<std::string> lines = result_.lines[id];  // copy: add_file may reallocate
    const Frame frame = include_stack_.back();
    bool in_block_comment = false;
    for (std::size_t index = first_index; index < lines.size(); ++index) {
      const std::string& line = lines[index];
      const bool commented_out = in_block_comment;
      in_block_comment = still_in_block_comment(line, in_block_comment);
      const Location where{result_.display_names[id], static_cast<int>(index) + 1};
      if (commented_out) {
        emit(line);
        continue;
      }
      if ((id != 0 || unit_) && is_version_directive(line))
        refuse(where, "#version belongs only on the glue shader's first line; remove it from this file");
      const auto name = include_name(line, where);
      if (!name) {
        emit(line);
        continue;
      }
      const std::string plain_name = fs::path(*name).lexically_normal().generic_string();  // "./x.glsl" is x.glsl
      if (unit_ && std::find(unit_->exercise_file_names.begin(), unit_->exercise_file_names.end(), plain_name) !=
                       unit_->exercise_file_names.end())
        refuse(where, fmt::format("#include \"{}\": exercise files are compiled on their own and linked together; "
                                  "its functions are already declared for you, remove this #include", *name));
      if (const auto declared = context_.exercise_declarations.find(*name);
          !unit_ && declared != context_.exercise_declarations.end()) {
        result_.exercises_used.push_back(*name);
        emit_generated(fmt::format("signature of {} (lab.toml)", *name), declared->second);
        emit(fmt::format("#line {} {}", encoded_line(id, static_cast<int>(index) + 2), id));
        continue;
      }

      const fs::path base = frame.is_exercise ? result_.files[frame.id].parent_path() : context_.lab_dir;
      const Resolved child{resolve_include(*name, base, rules_, where), frame.is_exercise};
      const bool in_cycle = std::any_of(include_stack_.begin(), include_stack_.end(),
                                        [&](const Frame& open) { return result_.files[open.id] == child.path; });
      if (in_cycle)
        refuse(where, fmt::format("#include cycle: {}; remove one of these includes", include_chain(child.path)));
      if (static_cast<int>(include_stack_.size()) > context_.max_depth)
        refuse(where, fmt::format("#include nesting deeper than {} levels ({}); include fewer levels",
                                  context_.max_depth, include_chain(child.path)));

      const int child_id = add_file(child.path, read_lines(child.path, where), unit_ && unit_->confidential);
      emit(fmt::format("#line {} {}", encoded_line(child_id, 1), child_id));
      include_stack_.push_back({child_id, child.is_exercise});
      inline_lines(child_id, 0);
      include_stack_.pop_back();
      emit(fmt::format("#line {} {}", encoded_line(id, static_cast<int>(index) + 2), id));
    }
  }

  const IncludeContext& context_;
  const ExerciseUnit* unit_ = nullptr;
  fs::path display_base_;
  IncludeRules rules_;
  std::vector<Frame> include_stack_;
  AssembledSource result_;
};

}  // namespace

AssembledSource assemble_shader(const fs::path& main_file, const IncludeContext& context,
                                const std::map<std::string, std::string>& defines) {
  return Assembler(context).assemble(main_file, defines);
}

AssembledSource assemble_exercise(const ExerciseUnit& unit, const std::map<std::string, std::string>& defines) {
  const IncludeContext context{};
  return Assembler(context, unit).assemble_unit(defines);
}

}  // namespace shadelab
