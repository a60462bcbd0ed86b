// link_program: shader objects -> one GL program, with honest messages.
#include "render/link_program.hpp"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <set>

#include "shadelab/error.hpp"

namespace shadelab {

namespace {

std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::size_t(std::max(length, 1)), '\0');
  if (is_program) glGetProgramInfoLog(object, length, nullptr, log.data());
  else glGetShaderInfoLog(object, length, nullptr, log.data());
  return log.c_str();
}

struct Object {
  const ShaderObjectSource* source;
  GLuint id = 0;
  std::vector<Diagnostic> diagnostics;
};

bool is_instructor_object(const ShaderObjectSource& object) {
  return object.exercise_file.empty() || (!object.source.confidential.empty() && object.source.confidential[0]);
}

// The function names an exercise's signature declares ("vec3 f(vec2 uv); float g()" -> f, g).
std::vector<std::string> function_names(const ExerciseSpec& exercise) {
  static const std::regex name_before_paren(R"(([A-Za-z_][A-Za-z0-9_]*)\s*\()");
  std::vector<std::string> names;
  const std::string text = exercise.declarations();
  for (std::sregex_iterator it(text.begin(), text.end(), name_before_paren), end; it != end; ++it)
    names.push_back((*it)[1]);
  return names;
}

// The identifiers a student may see: those written in the objects that are not an instructor's
// (the student's files, the glue, the lab's shared declarations, the exercise signatures).
std::set<std::string> public_identifiers(const std::vector<Object>& objects) {
  static const std::regex identifier(R"([A-Za-z_][A-Za-z0-9_]*)");
  std::set<std::string> names;
  for (const Object& o : objects) {
    const bool instructor_exercise = !o.source->exercise_file.empty() && is_instructor_object(*o.source);
    if (instructor_exercise) continue;
    const std::string& text = o.source->source.text;
    for (std::sregex_iterator it(text.begin(), text.end(), identifier), end; it != end; ++it) names.insert(it->str());
  }
  return names;
}

// Linker messages quote names (`f(float, int)'), never lines, but a name can be an instructor's
// private helper or global (a call cycle through a reference helper names it). A quoted span
// with any identifier the student could not have written is replaced.
void redact_instructor_names(std::vector<Diagnostic>& diagnostics, const std::set<std::string>& allowed) {
  static const std::regex quoted(R"(`([^`']*)')");
  static const std::regex identifier(R"([A-Za-z_][A-Za-z0-9_]*)");
  for (Diagnostic& d : diagnostics) {
    std::string out;
    auto last = d.message.cbegin();
    for (std::sregex_iterator it(d.message.begin(), d.message.end(), quoted), end; it != end; ++it) {
      const std::string span = (*it)[1];
      bool shown = true;
      for (std::sregex_iterator id(span.begin(), span.end(), identifier), stop; id != stop && shown; ++id)
        shown = allowed.count(id->str()) > 0;
      out.append(last, (*it)[0].first);
      out += shown ? (*it)[0].str() : std::string("`(a name in instructor code)'");
      last = (*it)[0].second;
    }
    out.append(last, d.message.cend());
    d.message = std::move(out);
  }
}

// The student object that writes `name` in its own file (not in the declarations put before it).
const Object* writer_of(const std::string& name, const std::vector<const Object*>& student_objects) {
  const std::regex word("\\b" + name + "\\b");
  for (const Object* o : student_objects)
    for (const std::string& line : o->source->source.lines.at(0))
      if (std::regex_search(line, word)) return o;
  return nullptr;
}

// Linker messages name functions, not lines. One that names an exercise's function is about the
// file that must define it: say so there, with the signature it must have.
// Any other linker message is the student's doing when one student file is linked (an isolated
// check): instructor objects link with each other on their own.
void locate_link_messages(std::vector<Diagnostic>& diagnostics, const std::vector<Object>& objects, const Lab& lab) {
  static const std::regex quoted_name(R"(`([A-Za-z_][A-Za-z0-9_]*)')");
  std::vector<const Object*> student_objects;
  for (const Object& o : objects)
    if (!is_instructor_object(*o.source)) student_objects.push_back(&o);
  for (Diagnostic& d : diagnostics) {
    if (!d.file.empty()) continue;
    std::smatch match;
    if (!std::regex_search(d.message, match, quoted_name)) match = std::smatch();
    if (student_objects.size() == 1) d.file = student_objects.front()->source->source.display_names[0];
    if (match.empty()) continue;
    if (const Object* writer = writer_of(match[1].str(), student_objects); writer && d.file.empty())
      d.file = writer->source->source.display_names[0];
    for (const ExerciseSpec& exercise : lab.exercises) {
      const auto names = function_names(exercise);
      if (std::find(names.begin(), names.end(), match[1].str()) == names.end()) continue;
      const auto owner = std::find_if(objects.begin(), objects.end(),
                                      [&](const Object& o) { return o.source->exercise_file == exercise.file; });
      if (owner == objects.end() || is_instructor_object(*owner->source)) {
        d.message += fmt::format(" (`{}` belongs to exercise {}: define only this exercise's functions here)",
                                 match[1].str(), exercise.name);
        break;
      }
      d.file = owner->source->source.display_names[0];
      d.message += fmt::format(" (this file must define `{}` with exactly this name, return type and parameter "
                               "types, as the lab README says)", exercise.signature);
      break;
    }
  }
}

[[noreturn]] void instructor_error(const Object& object) {
  const Diagnostic* first = object.diagnostics.empty() ? nullptr : &object.diagnostics.front();
  const std::string what = object.source->exercise_file.empty() ? "the lab's glue shader" : "an instructor's exercise file";
  throw InputError(fmt::format("{} does not compile: {}; fix this file (it is not the student's)", what,
                               first ? first->message : std::string("no message from the driver")),
                   first && !first->file.empty() ? first->file : object.source->source.display_names[0],
                   first ? first->line : 0);
}

// Links `chosen`; the program, or 0 with the linker's log in `log`.
GLuint try_link(const std::vector<const Object*>& chosen, std::string& log) {
  GLuint program = glCreateProgram();
  for (const Object* o : chosen) glAttachShader(program, o->id);
  glLinkProgram(program);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (linked) return program;
  log = info_log(program, true);
  glDeleteProgram(program);
  return 0;
}

std::vector<std::string> missing_files(const std::string& log, const Lab& lab);

// Linking every object failed. Link only what the glue really calls instead: start from the
// glue objects and add the exercise objects that define each function the linker reports
// missing. A file this draw does not call (broken, or defining a clashing function) then costs
// nothing, as when the glue's #if leaves its #include out; one it calls is the cause, named.
CompiledProgram link_what_is_called(const std::vector<Object>& compiled, const std::vector<Object>& failed,
                                    const std::string& full_log, const Lab& lab) {
  std::vector<const Object*> needed, needed_failed;
  for (const Object& o : compiled)
    if (o.source->exercise_file.empty()) needed.push_back(&o);
  CompiledProgram result;
  std::string log;
  bool grew = false;
  for (;;) {
    if ((result.id = try_link(needed, log))) return result;
    const std::vector<std::string> files = missing_files(log, lab);
    bool added = false;
    auto take = [&](const std::vector<Object>& objects, std::vector<const Object*>& into) {
      for (const Object& o : objects)
        if (std::find(files.begin(), files.end(), o.source->exercise_file) != files.end() &&
            std::find(into.begin(), into.end(), &o) == into.end())
          into.push_back(&o), added = true;
    };
    take(compiled, needed);
    take(failed, needed_failed);
    if (!needed_failed.empty()) {
      // The draw calls a file that does not compile: its compile errors are the cause.
      for (const Object* o : needed_failed)
        result.diagnostics.insert(result.diagnostics.end(), o->diagnostics.begin(), o->diagnostics.end());
      result.failure = "compile error";
      return result;
    }
    if (!added) break;
    grew = true;
  }
  if (!grew && !failed.empty()) {
    // A driver whose messages we cannot read: what did not compile is the likeliest cause.
    for (const Object& o : failed) result.diagnostics.insert(result.diagnostics.end(), o.diagnostics.begin(), o.diagnostics.end());
    result.failure = "compile error";
    return result;
  }
  // Not a missing function: the linker's own words (those of the full link if nothing was found).
  const std::string& shown = grew ? log : full_log;
  result.diagnostics = map_diagnostics(shown, AssembledSource{});
  std::vector<Object> linked;
  for (const Object* o : needed) linked.push_back(*o);
  locate_link_messages(result.diagnostics, linked, lab);
  redact_instructor_names(result.diagnostics, public_identifiers(compiled));
  result.failure = "link error";
  return result;
}


// The exercise files that define the functions a failed link reports missing.
std::vector<std::string> missing_files(const std::string& log, const Lab& lab) {
  static const std::regex unresolved(R"(unresolved reference to function `([A-Za-z_][A-Za-z0-9_]*)')");
  std::vector<std::string> files;
  for (std::sregex_iterator it(log.begin(), log.end(), unresolved), end; it != end; ++it)
    for (const ExerciseSpec& exercise : lab.exercises) {
      const auto names = function_names(exercise);
      if (std::find(names.begin(), names.end(), (*it)[1].str()) != names.end()) files.push_back(exercise.file);
    }
  return files;
}

// An exercise file is compiled into the stage of each glue that includes it. In a vertex shader
// the fragment-only built-ins do not exist, and the driver's words ("no function with name
// 'dFdx'") do not say why: say which stage, and from which glue file, where such a name is the cause.
void explain_stage(std::vector<Diagnostic>& diagnostics, const ShaderObjectSource& source, const ProgramSources& sources) {
  if (source.exercise_file.empty() || source.type != GL_VERTEX_SHADER) return;
  static const std::regex fragment_only(
      R"(\b(dFdx|dFdy|fwidth|dFdxFine|dFdyFine|dFdxCoarse|dFdyCoarse|fwidthFine|fwidthCoarse|discard|gl_FragCoord|gl_FrontFacing|gl_FragDepth|interpolateAt[A-Za-z]*)\b)");
  std::string glue = "the vertex glue";
  for (const ShaderObjectSource& o : sources.objects)
    if (o.exercise_file.empty() && o.type == GL_VERTEX_SHADER && !o.source.display_names.empty())
      glue = o.source.display_names[0];
  for (Diagnostic& d : diagnostics) {
    std::smatch match;
    if (!std::regex_search(d.message, match, fragment_only) && !std::regex_search(d.source_line, match, fragment_only))
      continue;
    d.message += fmt::format(" ({} is compiled into the vertex shader, {}: `{}` exists only in a fragment shader; "
                             "a vertex shader has no derivatives, so sample with textureLod)",
                             source.exercise_file, glue, match[1].str());
    return;  // once: the errors that follow from it are on the same line
  }
}

void compile_all(const ProgramSources& sources, std::vector<Object>& compiled, std::vector<Object>& failed) {
  for (const ShaderObjectSource& source : sources.objects) {
    Object object{&source, 0, {}};
    object.id = glCreateShader(source.type);
    const char* text = source.source.text.c_str();
    glShaderSource(object.id, 1, &text, nullptr);
    glCompileShader(object.id);
    GLint ok = 0;
    glGetShaderiv(object.id, GL_COMPILE_STATUS, &ok);
    if (ok) {
      compiled.push_back(object);
      continue;
    }
    object.diagnostics = map_diagnostics(info_log(object.id, false), source.source);
    explain_stage(object.diagnostics, source, sources);
    glDeleteShader(object.id);
    failed.push_back(std::move(object));
  }
}

}  // namespace

std::vector<std::string> exercises_called(const ProgramSources& sources, const Lab& lab) {
  std::vector<Object> compiled, failed;
  compile_all(sources, compiled, failed);
  std::vector<const Object*> linked;
  for (const Object& o : compiled)
    if (o.source->exercise_file.empty()) linked.push_back(&o);
  std::vector<std::string> called;
  std::string log;
  for (std::size_t round = 0; round <= lab.exercises.size(); ++round) {
    if (GLuint program = try_link(linked, log)) {
      glDeleteProgram(program);
      break;
    }
    bool added = false;
    for (const std::string& file : missing_files(log, lab)) {
      if (std::find(called.begin(), called.end(), file) != called.end()) continue;
      called.push_back(file), added = true;
      for (const Object& o : compiled)  // a file that does not compile is called all the same
        if (o.source->exercise_file == file) linked.push_back(&o);
    }
    if (!added) break;
  }
  for (const Object& o : compiled) glDeleteShader(o.id);
  return called;
}

CompiledProgram link_program(const ProgramSources& sources, const Lab& lab) {
  std::vector<Object> compiled, failed;
  compile_all(sources, compiled, failed);
  for (const Object& o : failed)
    if (is_instructor_object(*o.source)) {
      for (const Object& c : compiled) glDeleteShader(c.id);
      instructor_error(o);
    }

  CompiledProgram result;
  std::vector<const Object*> everything;
  for (const Object& o : compiled) everything.push_back(&o);
  std::string full_log;
  result.id = try_link(everything, full_log);
  if (!result.id) result = link_what_is_called(compiled, failed, full_log, lab);
  for (const Object& o : compiled) glDeleteShader(o.id);  // attached objects live on with the program
  return result;
}

}  // namespace shadelab
