// Compiling a lab program's shader objects and linking them, with messages located in the
// student's files and nothing quoted from an instructor's.
#pragma once
#include <string>
#include <vector>

#include "shadelab/lab.hpp"
#include "shadelab/shader_source.hpp"

namespace shadelab {

// One shader object of a program: a stage's glue (exercise_file empty) or one exercise file.
struct ShaderObjectSource {
  unsigned type = 0;           // GL_VERTEX_SHADER or GL_FRAGMENT_SHADER
  std::string exercise_file;   // the exercise file name, empty for the glue
  AssembledSource source;
};

struct ProgramSources {
  std::vector<ShaderObjectSource> objects;
};

// A linked program (id != 0), or the diagnostics that say why not.
struct CompiledProgram {
  unsigned id = 0;
  std::vector<Diagnostic> diagnostics;
  std::string failure;
};

// Compiles every object and links those that compiled. A student file that does not compile
// costs only the programs that call it: if the others link without it, the program is fine.
// Throws InputError (instructor input, exit 2) when the glue or an instructor's exercise file
// does not compile, naming file:line and never quoting a confidential line.
CompiledProgram link_program(const ProgramSources& sources, const Lab& lab);

// The exercise files the program really calls (linked starting from the glue, adding the file
// that defines each function the linker reports missing), whether or not they compile.
std::vector<std::string> exercises_called(const ProgramSources& sources, const Lab& lab);

}  // namespace shadelab
