// A draw's program: the glue and the exercise files the job names, assembled as separate shader
// objects, then compiled and linked once per distinct source.
#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "render/renderer_state.hpp"
#include "shadelab/error.hpp"

namespace shadelab {

namespace {

std::string define_text(const nlohmann::json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return fmt::format("{:.9g}", v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// The glue's #version line (assemble_shader made sure it has one), for its exercise objects.
std::string first_version_line(const AssembledSource& glue) {
  for (const auto& line : glue.lines.at(0))
    if (line.find("#version") != std::string::npos) return line;
  return {};
}

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  return in ? text.str() : std::string("\0unreadable", 11);
}

}  // namespace

ProgramSources Renderer::State::sources(const RenderJob& job, const Lab& lab, const DrawSpec& draw) {
  IncludeContext inc;
  inc.lab_dir = lab.dir;
  inc.display_base = display_base;
  for (const auto& e : lab.exercises) inc.exercise_declarations[e.file] = e.declarations();
  std::map<std::string, std::string> defines{{"SHADELAB", "1"}};
  for (auto& [k, v] : job.defines.items()) defines[k] = define_text(v);
  std::vector<std::string> exercise_names;
  for (const auto& e : lab.exercises) exercise_names.push_back(e.file);

  ProgramSources p;
  for (auto [type, glue_file] : {std::pair{GLenum(GL_VERTEX_SHADER), draw.vertex}, {GLenum(GL_FRAGMENT_SHADER), draw.fragment}}) {
    p.objects.push_back({type, "", assemble_shader(glue_file, inc, defines)});
    const AssembledSource& glue = p.objects.back().source;
    const std::string version_line = first_version_line(glue);
    std::vector<std::string> done;
    for (const std::string& name : glue.exercises_used) {
      if (std::find(done.begin(), done.end(), name) != done.end()) continue;
      done.push_back(name);
      const auto chosen = job.exercise_files.find(name);
      if (chosen == job.exercise_files.end())
        throw InputError(fmt::format("the render names no file for exercise file '{}'", name), lab.toml_file);
      ExerciseUnit unit;
      unit.file = chosen->second.path;
      unit.root = chosen->second.root;
      unit.confidential = chosen->second.confidential;
      unit.version_line = version_line;
      unit.stage = type == GL_VERTEX_SHADER ? "vertex" : "fragment";
      unit.shared_declarations = lab.shared_declarations;
      for (const auto& e : lab.exercises)
        if (e.file != name) unit.other_declarations += e.declarations();
      unit.exercise_file_names = exercise_names;
      unit.display_base = display_base;
      // The check's (or --define's) macros are the glue's business: an exercise file gets only
      // SHADELAB, so no define can change how an instructor's file compiles or make it say where
      // an identifier of its own appears.
      p.objects.push_back({type, name, assemble_exercise(unit, {{"SHADELAB", "1"}})});
    }
  }
  return p;
}

const CompiledProgram& Renderer::State::program(const RenderJob& job, const Lab& lab, const DrawSpec& draw,
                                                double& compile_ms) {
  std::string what = lab.name + "\x1e" + draw.vertex.string() + "\x1e" + draw.fragment.string() + "\x1e" +
                     job.defines.dump() + "\x1e";
  for (const auto& [name, f] : job.exercise_files)
    what += name + "=" + f.path + "|" + f.root + "|" + (f.confidential ? "1" : "0") + "\x1e";
  auto cached = assembled.find(what);
  const bool fresh = cached != assembled.end() && std::all_of(cached->second.files.begin(), cached->second.files.end(),
                                                              [](const auto& f) { return file_text(f.first) == f.second; });
  if (!fresh) {
    CachedSources entry;
    entry.sources = sources(job, lab, draw);  // throws for a missing include and the like: nothing cached
    for (const auto& o : entry.sources.objects) {
      entry.program_key += std::to_string(o.type) + "\x1e" + o.source.text + "\x1f";
      for (const auto& file : o.source.files)
        if (*file.begin() != "<generated>" && std::none_of(entry.files.begin(), entry.files.end(), [&](const auto& f) { return f.first == file; }))
          entry.files.emplace_back(file, file_text(file));
    }
    cached = assembled.insert_or_assign(what, std::move(entry)).first;
  }
  const std::string& key = cached->second.program_key;
  auto it = programs.find(key);
  if (it != programs.end()) return it->second;
  auto t0 = RenderClock::now();
  CompiledProgram p = link_program(cached->second.sources, lab);
  compile_ms += ms_since(t0);
  return programs[key] = std::move(p);
}

}  // namespace shadelab
