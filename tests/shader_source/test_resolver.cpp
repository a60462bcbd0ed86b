// Unit tests of assemble_shader (the glue object) and assemble_exercise (one object per exercise
// file): #include resolution, confinement, #line framing, defines, confidential files.
#include "shadelab/shader_source.hpp"
#include "test_support.hpp"

using namespace shadelab;
using namespace shader_source_test;
namespace fs = std::filesystem;

namespace {

// A lab folder, a submission and a reference beside each other, plus a file outside all of them.
struct LabTree {
  ScratchFolder scratch;
  fs::path lab = scratch.root() / "labs/parallax";
  fs::path student = scratch.root() / "student/parallax";
  fs::path reference = scratch.root() / "reference/parallax";

  LabTree() {
    scratch.write("labs/parallax/surface.frag",
                  "#version 330 core\nout vec4 frag_color;\n#include \"normal_map.glsl\"\nvoid main() { frag_color = vec4(1.0); }\n");
    scratch.write("student/parallax/normal_map.glsl", "vec3 f() {\n  return vec3(0.0);\n}\n");
    scratch.write("reference/parallax/normal_map.glsl", "vec3 f() { return vec3(1.0); }\n");
    scratch.write("reference/parallax/solution_helpers.glsl", "float secret_helper() { return 1.0; }\n");
    scratch.write("secret.glsl", "float secret() { return 42.0; }\n");
  }

  // The context of the glue: normal_map.glsl is an exercise, declared as `vec3 f();`.
  IncludeContext student_context() const {
    IncludeContext context;
    context.lab_dir = lab;
    context.exercise_declarations = {{"normal_map.glsl", "vec3 f();\n"}};
    context.display_base = scratch.root();
    return context;
  }

  // The student's normal_map.glsl as its own object.
  ExerciseUnit student_unit() const {
    ExerciseUnit unit;
    unit.file = student / "normal_map.glsl";
    unit.root = student;
    unit.version_line = "#version 330 core";
    unit.exercise_file_names = {"normal_map.glsl", "parallax.glsl"};
    unit.display_base = scratch.root();
    return unit;
  }

  fs::path glue(const std::string& name, const std::string& text) const {
    return scratch.write("labs/parallax/" + name, text);
  }
};

void exercise_include_becomes_its_declarations() {
  LabTree tree;
  const auto source = assemble_shader(tree.lab / "surface.frag", tree.student_context());
  EXPECT_EQ(source.text, std::string("#version 330 core\n"
                                     "out vec4 frag_color;\n"
                                     "#line 100001 1\n"
                                     "vec3 f();\n"
                                     "#line 4 0\n"
                                     "void main() { frag_color = vec4(1.0); }\n"));
  EXPECT(source.exercises_used == std::vector<std::string>{"normal_map.glsl"});
  EXPECT_EQ(source.display_names.size(), 2u);
  EXPECT(source.text.find("return vec3") == std::string::npos);  // no exercise text in the glue
}

void exercise_unit_is_framed_with_line_directives() {
  LabTree tree;
  tree.scratch.write("labs/parallax/types.glsl", "struct S { float a; };\n");
  ExerciseUnit unit = tree.student_unit();
  unit.shared_declarations = {tree.lab / "types.glsl"};
  unit.other_declarations = "vec2 g(vec2 uv);\n";
  const auto source = assemble_exercise(unit, {{"SHADELAB", "1"}});
  EXPECT_EQ(source.text, std::string("#version 330 core\n"
                                     "#define SHADELAB 1\n"
                                     "#line 100001 1\n"
                                     "struct S { float a; };\n"
                                     "#line 200001 2\n"
                                     "vec2 g(vec2 uv);\n"
                                     "#line 1 0\n"
                                     "vec3 f() {\n"
                                     "  return vec3(0.0);\n"
                                     "}\n"));
  EXPECT_EQ(source.display_names.size(), 3u);
  if (source.display_names.size() == 3) {
    EXPECT_EQ(source.display_names[0], std::string("student/parallax/normal_map.glsl"));
    EXPECT_EQ(source.display_names[1], std::string("labs/parallax/types.glsl"));
    EXPECT_EQ(source.files[0], fs::canonical(tree.student / "normal_map.glsl"));
    EXPECT_EQ(source.lines[0].size(), 3u);
    EXPECT_EQ(source.lines[0][1], std::string("  return vec3(0.0);"));
    EXPECT(!source.confidential[0]);
  }
}

void instructor_units_are_confidential() {
  LabTree tree;
  ExerciseUnit unit = tree.student_unit();
  unit.file = tree.reference / "normal_map.glsl";
  unit.root = tree.reference;
  unit.confidential = true;
  tree.scratch.write("reference/parallax/normal_map.glsl", "#include \"solution_helpers.glsl\"\nvec3 f() { return vec3(1.0); }\n");
  const auto source = assemble_exercise(unit);
  EXPECT_EQ(source.display_names.at(0), std::string("reference/parallax/normal_map.glsl"));
  EXPECT(source.confidential == std::vector<bool>(source.files.size(), true));
  // A message located in it names the file and line and quotes nothing.
  const auto diagnostics = map_diagnostics("0:100001(3): error: `secret_helper' redeclared\n0:2(1): error: x\n", source);
  EXPECT_EQ(diagnostics.size(), 2u);
  for (const auto& d : diagnostics) {
    EXPECT(d.instructor_code);
    EXPECT(d.source_line.empty() && d.excerpt.empty());
    EXPECT(d.format().find("return") == std::string::npos);
  }
}

void nested_includes_resolve_in_lab_or_exercise_folder() {
  LabTree tree;
  // From the glue and lab helpers, names resolve in the lab folder; from an exercise file, in the
  // exercise file's folder (the student's util.glsl, not the lab's).
  tree.scratch.write("labs/parallax/common/helpers.glsl", "// helpers\n#include \"noise.glsl\"\nfloat h() { return n(); }\n");
  tree.scratch.write("labs/parallax/noise.glsl", "float n() { return 0.5; }\n");
  tree.scratch.write("labs/parallax/util.glsl", "lab util must not be used\n");
  tree.scratch.write("student/parallax/util.glsl", "float u() { return 2.0; }");  // no final newline
  tree.scratch.write("student/parallax/normal_map.glsl", "#include \"util.glsl\"\r\nvec3 f() { return vec3(u()); }\r\n");
  const auto main_file = tree.glue("nested.frag",
                                   "#version 330 core\n#include \"common/helpers.glsl\"\n#include \"normal_map.glsl\"\nvoid main() {}\n");
  const auto source = assemble_shader(main_file, tree.student_context());
  EXPECT_EQ(source.text, std::string("#version 330 core\n"
                                     "#line 100001 1\n"
                                     "// helpers\n"
                                     "#line 200001 2\n"
                                     "float n() { return 0.5; }\n"
                                     "#line 100003 1\n"
                                     "float h() { return n(); }\n"
                                     "#line 3 0\n"
                                     "#line 300001 3\n"
                                     "vec3 f();\n"
                                     "#line 4 0\n"
                                     "void main() {}\n"));
  const auto unit = assemble_exercise(tree.student_unit());
  EXPECT_EQ(unit.text, std::string("#version 330 core\n"
                                   "#line 1 0\n"
                                   "#line 100001 1\n"
                                   "float u() { return 2.0; }\n"
                                   "#line 2 0\n"
                                   "vec3 f() { return vec3(u()); }\n"));
  const std::vector<std::string> expected_names = {"student/parallax/normal_map.glsl", "student/parallax/util.glsl"};
  EXPECT(unit.display_names == expected_names);
}

void same_file_included_twice_keeps_one_id() {
  LabTree tree;
  tree.scratch.write("labs/parallax/consts.glsl", "const float k = 1.0;\n");
  const auto main_file = tree.glue("twice.frag", "#version 330 core\n#include \"consts.glsl\"\n#include \"consts.glsl\"\n");
  const auto source = assemble_shader(main_file, tree.student_context());
  EXPECT_EQ(source.files.size(), 2u);
  EXPECT_EQ(source.text, std::string("#version 330 core\n#line 100001 1\nconst float k = 1.0;\n#line 3 0\n"
                                     "#line 100001 1\nconst float k = 1.0;\n#line 4 0\n"));
}

void other_exercises_cannot_be_included() {
  LabTree tree;
  // Exercise files are linked, never inlined into each other: by name, an include of one is
  // refused (in an isolated check it would be the reference's answer).
  tree.scratch.write("student/parallax/normal_map.glsl", "\n#include \"parallax.glsl\"\nvec3 f();\n");
  EXPECT_INPUT_ERROR(assemble_exercise(tree.student_unit()), "compiled on their own",
                     "student/parallax/normal_map.glsl", 2);
}

void missing_file_names_the_including_file_and_line() {
  LabTree tree;
  const auto main_file = tree.glue("missing.frag", "#version 330 core\n\n#include \"nope.glsl\"\n");
  const auto message = EXPECT_INPUT_ERROR(assemble_shader(main_file, tree.student_context()),
                                          "file not found", "labs/parallax/missing.frag", 3);
  EXPECT(message.find("labs/parallax/nope.glsl") != std::string::npos);
  // From an exercise file the error points at the student's file and line.
  tree.scratch.write("student/parallax/normal_map.glsl", "vec3 f();\n#include \"helper.glsl\"\n");
  EXPECT_INPUT_ERROR(assemble_exercise(tree.student_unit()), "#include \"helper.glsl\": no such file",
                     "student/parallax/normal_map.glsl", 2);
}

void cycles_are_refused_with_the_chain() {
  LabTree tree;
  tree.scratch.write("labs/parallax/a.glsl", "float a();\n#include \"b.glsl\"\n");
  tree.scratch.write("labs/parallax/b.glsl", "#include \"a.glsl\"\n");
  const auto main_file = tree.glue("cycle.frag", "#version 330 core\n#include \"a.glsl\"\n");
  EXPECT_INPUT_ERROR(assemble_shader(main_file, tree.student_context()),
                     "#include cycle: labs/parallax/cycle.frag -> labs/parallax/a.glsl -> labs/parallax/b.glsl "
                     "-> labs/parallax/a.glsl",
                     "labs/parallax/b.glsl", 1);
  tree.scratch.write("labs/parallax/self.glsl", "#include \"self.glsl\"\n");
  const auto self_main = tree.glue("self.frag", "#version 330 core\n#include \"self.glsl\"\n");
  EXPECT_INPUT_ERROR(assemble_shader(self_main, tree.student_context()), "cycle", "labs/parallax/self.glsl", 1);
}

void escapes_are_refused() {
  LabTree tree;
  const auto unit = tree.student_unit();
  tree.scratch.write("student/parallax/normal_map.glsl", "#include \"../../reference/parallax/solution_helpers.glsl\"\n");
  EXPECT_INPUT_ERROR(assemble_exercise(unit), "`..` is not allowed",
                     "student/parallax/normal_map.glsl", 1);
  tree.scratch.write("student/parallax/normal_map.glsl", "\n#include \"sub/../x.glsl\"\n");
  EXPECT_INPUT_ERROR(assemble_exercise(unit), "`..` is not allowed",
                     "student/parallax/normal_map.glsl", 2);
  tree.scratch.write("student/parallax/normal_map.glsl", "#include \"" + (tree.reference / "normal_map.glsl").string() + "\"\n");
  EXPECT_INPUT_ERROR(assemble_exercise(unit), "absolute paths are not allowed",
                     "student/parallax/normal_map.glsl", 1);
  // A link inside the submission that points at the reference or outside every root.
  fs::create_symlink(tree.reference / "solution_helpers.glsl", tree.student / "linked.glsl");
  fs::create_symlink(tree.scratch.root() / "secret.glsl", tree.student / "secret_link.glsl");
  fs::create_directory_symlink(tree.reference, tree.student / "linked_folder");
  for (const std::string name : {"linked.glsl", "secret_link.glsl", "linked_folder/normal_map.glsl"}) {
    tree.scratch.write("student/parallax/normal_map.glsl", "vec3 f();\n#include \"" + name + "\"\n");
    // The same words as for a missing file, and no path: nothing is learnt about outside files.
    const auto message = EXPECT_INPUT_ERROR(assemble_exercise(unit), "no such file in this exercise file's folder",
                                            "student/parallax/normal_map.glsl", 2);
    EXPECT(message.find("reference") == std::string::npos && message.find(tree.scratch.root().string()) == std::string::npos);
  }
  // A hard link keeps its path inside the folder while its content is the reference's.
  fs::create_hard_link(tree.reference / "solution_helpers.glsl", tree.student / "hard.glsl");
  tree.scratch.write("student/parallax/normal_map.glsl", "vec3 f();\n#include \"hard.glsl\"\n");
  EXPECT_INPUT_ERROR(assemble_exercise(unit), "hard link", "student/parallax/normal_map.glsl", 2);
  // "./x.glsl" names an exercise file as much as "x.glsl" does.
  tree.scratch.write("student/parallax/normal_map.glsl", "#include \"./parallax.glsl\"\n");
  EXPECT_INPUT_ERROR(assemble_exercise(unit), "compiled on their own", "student/parallax/normal_map.glsl", 1);
  // The exercise file itself a link to the reference answer, or reached through a linked folder.
  fs::remove(tree.student / "normal_map.glsl");
  fs::create_symlink(tree.reference / "normal_map.glsl", tree.student / "normal_map.glsl");
  EXPECT_INPUT_ERROR(assemble_exercise(unit), "real files, not links", "student/parallax/normal_map.glsl", 0);
  ExerciseUnit through_folder = unit;
  through_folder.root = tree.student / "linked_folder";
  through_folder.file = tree.student / "linked_folder/normal_map.glsl";
  EXPECT_INPUT_ERROR(assemble_exercise(through_folder), "real files, not links",
                     "student/parallax/linked_folder/normal_map.glsl", 0);
  // A link loop is a message about that file, not an internal error.
  fs::remove(tree.student / "normal_map.glsl");
  fs::create_symlink(tree.student / "normal_map.glsl", tree.student / "normal_map.glsl");
  EXPECT_INPUT_ERROR(assemble_exercise(unit), "link loop", "student/parallax/normal_map.glsl", 0);
}

void nesting_depth_is_limited() {
  LabTree tree;
  for (int level = 1; level <= 5; ++level)
    tree.scratch.write("labs/parallax/d" + std::to_string(level) + ".glsl",
                       level < 5 ? "#include \"d" + std::to_string(level + 1) + ".glsl\"\n" : "float deepest();\n");
  const auto main_file = tree.glue("deep.frag", "#version 330 core\n#include \"d1.glsl\"\n");
  IncludeContext context = tree.student_context();
  context.max_depth = 5;
  EXPECT(assemble_shader(main_file, context).text.find("float deepest();") != std::string::npos);
  context.max_depth = 3;
  EXPECT_INPUT_ERROR(assemble_shader(main_file, context), "deeper than 3 levels", "labs/parallax/d3.glsl", 1);
}

void binary_and_misplaced_version_are_refused() {
  LabTree tree;
  tree.scratch.write("labs/parallax/texture.glsl", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  const auto main_file = tree.glue("binary.frag", "#version 330 core\n#include \"texture.glsl\"\n");
  EXPECT_INPUT_ERROR(assemble_shader(main_file, tree.student_context()), "not a text file",
                     "labs/parallax/binary.frag", 2);
  tree.scratch.write("student/parallax/normal_map.glsl", "#version 330 core\nvec3 f();\n");
  EXPECT_INPUT_ERROR(assemble_exercise(tree.student_unit()), "#version belongs only",
                     "student/parallax/normal_map.glsl", 1);
  const auto angle = tree.glue("angle.frag", "#version 330 core\n#include <normal_map.glsl>\n");
  EXPECT_INPUT_ERROR(assemble_shader(angle, tree.student_context()), "quoted form", "labs/parallax/angle.frag", 2);
  const auto trailing = tree.glue("trailing.frag", "#version 330 core\n#include \"normal_map.glsl\" junk\n");
  EXPECT_INPUT_ERROR(assemble_shader(trailing, tree.student_context()), "after #include",
                     "labs/parallax/trailing.frag", 2);
}

void commented_includes_are_left_alone() {
  LabTree tree;
  const std::string body = "#version 330 core\n// #include \"missing.glsl\"\n/* notes\n#include \"missing.glsl\"\n*/\n"
                           "#include \"normal_map.glsl\" // the exercise\nvoid main() {}\n";
  const auto source = assemble_shader(tree.glue("comments.frag", body), tree.student_context());
  EXPECT_EQ(source.text, std::string("#version 330 core\n// #include \"missing.glsl\"\n/* notes\n#include \"missing.glsl\"\n*/\n"
                                     "#line 100001 1\nvec3 f();\n#line 7 0\nvoid main() {}\n"));
}

void defines_follow_version_and_keep_numbering() {
  LabTree tree;
  const auto main_file = tree.glue("defines.frag", "#version 330 core\nvoid main() {}\n");
  const auto source = assemble_shader(main_file, tree.student_context(), {{"TECHNIQUE", "2"}, {"SHADELAB", "1"}});
  EXPECT_EQ(source.text, std::string("#version 330 core\n#define SHADELAB 1\n#define TECHNIQUE 2\n#line 2 0\nvoid main() {}\n"));
  const auto commented = tree.glue("header.frag", "// glue header\n\n#version 330 core\nvoid main() {}\n");
  EXPECT_EQ(assemble_shader(commented, tree.student_context(), {{"A", "1.5"}}).text,
            std::string("// glue header\n\n#version 330 core\n#define A 1.5\n#line 4 0\nvoid main() {}\n"));
  EXPECT_INPUT_ERROR(assemble_shader(main_file, tree.student_context(), {{"2BAD", "1"}}), "not a GLSL identifier",
                     "labs/parallax/defines.frag", 0);
}

void missing_version_is_refused() {
  LabTree tree;
  const auto main_file = tree.glue("noversion.frag", "\nout vec4 frag_color;\nvoid main() {}\n");
  EXPECT_INPUT_ERROR(assemble_shader(main_file, tree.student_context()), "#version 330 core",
                     "labs/parallax/noversion.frag", 2);
  const auto empty = tree.glue("empty.frag", "");
  EXPECT_INPUT_ERROR(assemble_shader(empty, tree.student_context()), "must start with a #version",
                     "labs/parallax/empty.frag", 1);
  EXPECT_INPUT_ERROR(assemble_shader(tree.lab / "absent.frag", tree.student_context()), "cannot open",
                     (tree.lab / "absent.frag").generic_string(), 0);
}

// The render cache's code key: comments and trailing blanks are not code, lines keep their numbers.
void comments_are_not_code() {
  const std::string a = "float f() {\n  return 1.0; // one\n}\n";
  const std::string b = "float f() {   \n  return 1.0; /* un */\n}\n// added at the end\n\n";
  EXPECT(code_without_comments(a).has_value() && code_without_comments(a) == code_without_comments(b));
  auto code = [](const std::string& text) { return code_without_comments(text).value_or("<none>"); };
  EXPECT_EQ(code("a /* x\ny */ b\n"), std::string("a\n b"));  // the newline stays
  EXPECT_EQ(code("a/**/b"), std::string("a b"));  // a comment separates tokens
  EXPECT(code_without_comments("return 1.0;") != code_without_comments("return 2.0;"));
  EXPECT(!code_without_comments("x // continued \\\ny").has_value());  // a line continuation: keyed exactly
  EXPECT(!code_without_comments("x /* never closed").has_value());
  EXPECT_EQ(code("#include \"a//b.glsl\"\n"), std::string("#include \"a//b.glsl\""));
}

}  // namespace

int test_resolver(int, char*[]) {
  comments_are_not_code();
  exercise_include_becomes_its_declarations();
  exercise_unit_is_framed_with_line_directives();
  instructor_units_are_confidential();
  nested_includes_resolve_in_lab_or_exercise_folder();
  same_file_included_twice_keeps_one_id();
  other_exercises_cannot_be_included();
  missing_file_names_the_including_file_and_line();
  cycles_are_refused_with_the_chain();
  escapes_are_refused();
  nesting_depth_is_limited();
  binary_and_misplaced_version_are_refused();
  commented_includes_are_left_alone();
  defines_follow_version_and_keep_numbering();
  missing_version_is_refused();
  return report("test_resolver");
}
