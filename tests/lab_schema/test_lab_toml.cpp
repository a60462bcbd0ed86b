// lab.toml errors name the file, the line and the key; a good lab loads with every field.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "../common/expect.hpp"
#include "shadelab/error.hpp"
#include "shadelab/lab.hpp"
#include "shadelab/views.hpp"

namespace fs = std::filesystem;
using namespace shadelab;
using shadelab::test::failures;


static const char* kGood = R"([lab]
name = "demo"
title = "Demo"
resolution = [48, 32]

[light]
position = [1.0, 2.0, 3.0]

[uniforms]
height_scale = 0.05
tint = [1.0, 0.5, 0.25]

[meshes.quad]
generator = "quad"

[textures.height_map]
generator = "checker"
size = 64
format = "r16"

[views.front]
eye = [0.0, 0.0, 2.0]

[random_views]
polar_deg = [0.0, 60.0]
params = { height_scale = [0.02, 0.08] }

[[draws]]
program = "surface"
mesh = "quad"
vertex = "a.vert"
fragment = "a.frag"
model = { translate = [0.0, 1.0, 0.0] }
blend = "alpha"
depth_write = false

[[exercises]]
name = "shade"
file = "shade.glsl"
signature = "vec3 shade(vec2 uv);"

[[checks]]
name = "shade_check"
exercise = "shade"
program = "surface"
views = ["front"]
random_views = 2
params = [{}, { height_scale = 0.1 }]
points = 3.0
require = { ssim_min = 0.9 }
expect = { ssim_min = 0.99 }
)";

static fs::path make_lab(const fs::path& base, const std::string& name, const std::string& toml) {
  fs::path dir = base / name / "demo";
  fs::create_directories(dir);
  std::ofstream(dir / "lab.toml") << toml;
  std::ofstream(dir / "a.vert") << "#version 330 core\nvoid main() {}\n";
  std::ofstream(dir / "a.frag") << "#version 330 core\nvoid main() {}\n";
  return dir;
}

// Loads a lab whose text is kGood with `from` replaced by `to`; expects an InputError whose
// located() text holds every string of `needles` and whose line is `line` (0 = any).
static void expect_error(const fs::path& base, const std::string& name, const std::string& from, const std::string& to,
                         std::vector<std::string> needles, int line) {
  std::string text = kGood;
  auto pos = text.find(from);
  EXPECT(pos != std::string::npos, "{}: test setup: '{}' not in the good lab", name, from);
  if (pos == std::string::npos) return;
  text.replace(pos, from.size(), to);
  fs::path dir = make_lab(base, name, text);
  try {
    load_lab(dir);
    EXPECT(false, "{}: loaded without error", name);
  } catch (const InputError& e) {
    std::string msg = e.located();
    for (auto& n : needles) EXPECT(msg.find(n) != std::string::npos, "{}: message lacks '{}': {}", name, n, msg);
    EXPECT(msg.find("lab.toml") != std::string::npos, "{}: message must name lab.toml: {}", name, msg);
    if (line) EXPECT(e.line() == line, "{}: line {} expected {}: {}", name, e.line(), line, msg);
  }
}

int main() {
  fs::path base = fs::temp_directory_path() / fmt::format("shadelab_lab_toml_{}", ::getpid());
  fs::remove_all(base);

  // The good lab: every field read.
  Lab lab = load_lab(make_lab(base, "good", kGood));
  EXPECT(lab.name == "demo" && lab.title == "Demo", "name/title");
  EXPECT(lab.resolution[0] == 48 && lab.resolution[1] == 32, "resolution");
  EXPECT(lab.light_position == glm::vec3(1, 2, 3), "light");
  EXPECT(lab.uniforms["height_scale"].get<double>() == 0.05, "uniforms");
  EXPECT(lab.textures.at("height_map").format == "r16" && lab.textures.at("height_map").request.size == 64, "texture");
  EXPECT(lab.draws.size() == 1 && lab.draws[0].blend == "alpha" && !lab.draws[0].depth_write, "draw state");
  EXPECT(lab.draws[0].model[3][1] == 1.0f, "model translate");
  EXPECT(lab.checks.size() == 1 && lab.checks[0].params.size() == 2 && lab.checks[0].random_views == 2, "check");
  EXPECT(lab.checks[0].require.limits.at("ssim") == 0.9 && lab.checks[0].expect.limits.at("ssim") == 0.99, "thresholds");
  EXPECT(lab.random_views && lab.random_views->polar_deg[1] == 60.0f, "random views");

  // Typos and wrong types: file, line and key.
  expect_error(base, "typo_top", "[light]", "[lihgt]", {"unknown key 'lihgt'", "light"}, 6);
  expect_error(base, "typo_check", "points = 3.0", "pionts = 3.0", {"unknown key 'pionts'", "[[checks]]"}, 49);
  expect_error(base, "typo_threshold", "require = { ssim_min = 0.9 }", "require = { sim_min = 0.9 }",
               {"unknown key 'sim_min'", "ssim_min"}, 0);
  expect_error(base, "wrong_type", "resolution = [48, 32]", "resolution = \"big\"", {"'resolution'", "array of 2 numbers"}, 4);
  expect_error(base, "syntax", "title = \"Demo\"", "title = \"Demo", {"TOML syntax error"}, 3);
  expect_error(base, "undefined_mesh", "mesh = \"quad\"", "mesh = \"cube\"", {"no [meshes.cube]"}, 0);
  expect_error(base, "undefined_view", "views = [\"front\"]", "views = [\"back\"]", {"no [views.back]"}, 0);
  expect_error(base, "undefined_exercise", "exercise = \"shade\"", "exercise = \"shading\"", {"no exercise named 'shading'"}, 0);
  expect_error(base, "unknown_generator", "generator = \"checker\"", "generator = \"chekcer\"",
               {"unknown texture generator 'chekcer'", "bricks"}, 0);
  expect_error(base, "unknown_param", "format = \"r16\"", "format = \"r16\"\nparams = { tiles = 4 }",
               {"no parameter 'tiles'"}, 0);
  expect_error(base, "escaping_path", "vertex = \"a.vert\"", "vertex = \"../a.vert\"", {"inside the lab folder"}, 0);
  expect_error(base, "missing_file", "vertex = \"a.vert\"", "vertex = \"b.vert\"", {"'b.vert' does not exist"}, 0);
  expect_error(base, "bad_format", "format = \"r16\"", "format = \"r17\"", {"unknown format"}, 0);
  expect_error(base, "no_threshold", "require = { ssim_min = 0.9 }", "", {"at least one threshold"}, 0);
  expect_error(base, "name_mismatch", "name = \"demo\"", "name = \"other\"", {"must equal the folder name"}, 0);
  expect_error(base, "bad_uniform", "height_scale = 0.05", "height_scale = \"big\"", {"'height_scale' must be a number"}, 0);

  // Values out of range or not integers, where a count or a size is expected.
  expect_error(base, "negative_random_views", "random_views = 2", "random_views = -1", {"between 0 and 1000"}, 0);
  expect_error(base, "fractional_random_views", "random_views = 2", "random_views = 1.5", {"must be an integer"}, 0);
  // A check's random views narrowed: within the lab's range, and only where it has random views.
  expect_error(base, "random_polar_outside", "random_views = 2", "random_views = 2\nrandom_polar_deg = [30.0, 80.0]",
               {"'random_polar_deg'", "leaves [random_views]' range [0, 60]"}, 0);
  expect_error(base, "random_polar_reversed", "random_views = 2", "random_views = 2\nrandom_polar_deg = [50.0, 20.0]",
               {"not a range"}, 0);
  expect_error(base, "random_azimuth_no_views", "random_views = 2", "random_views = 0\nrandom_azimuth_deg = [0.0, 90.0]",
               {"'random_azimuth_deg'", "it has none"}, 0);
  expect_error(base, "bad_check_resolution", "points = 3.0", "points = 3.0\nresolution = [-8, 64]",
               {"two integers between 1 and 4096"}, 0);
  expect_error(base, "bad_texture_size", "size = 64", "size = -4", {"between 1 and 8192"}, 0);
  expect_error(base, "missing_signature", "signature = \"vec3 shade(vec2 uv);\"", "", {"'signature'", "is required"}, 0);
  expect_error(base, "body_in_signature", "signature = \"vec3 shade(vec2 uv);\"",
               "signature = \"vec3 shade(vec2 uv) { return vec3(0.0); }\"", {"function prototypes"}, 0);
  expect_error(base, "missing_shared_declarations", "[lab]\n", "[lab]\nshared_declarations = [\"types.glsl\"]\n",
               {"'types.glsl' must name a file of the lab folder"}, 0);
  expect_error(base, "nan_uniform", "height_scale = 0.05", "height_scale = nan", {"finite"}, 0);

  // Values that cannot grade: negative points, a field of view outside (0, 180), no view direction.
  expect_error(base, "negative_points", "points = 3.0", "points = -1.0", {"'points'", ">= 0"}, 49);
  expect_error(base, "fov_zero", "eye = [0.0, 0.0, 2.0]", "eye = [0.0, 0.0, 2.0]\nfov = 0.0", {"'fov'", "(0, 180)"}, 23);
  expect_error(base, "fov_180", "eye = [0.0, 0.0, 2.0]", "eye = [0.0, 0.0, 2.0]\nfov = 180.0", {"'fov'", "(0, 180)"}, 23);
  expect_error(base, "eye_is_target", "eye = [0.0, 0.0, 2.0]", "eye = [0.0, 0.0, 0.0]", {"'eye'", "equals the target"}, 22);
  expect_error(base, "random_fov", "polar_deg = [0.0, 60.0]", "polar_deg = [0.0, 60.0]\nfov = 190.0",
               {"'fov'", "[random_views]", "(0, 180)"}, 26);
  expect_error(base, "random_distance", "polar_deg = [0.0, 60.0]", "polar_deg = [0.0, 60.0]\ndistance = [0.0, 2.0]",
               {"'distance'", "> 0"}, 26);
  EXPECT(lab.views.at("front").line == 21, "a view knows its line in lab.toml: {}", lab.views.at("front").line);

  // Languages: a text is a plain string or a table of the lab's languages, loaded in lab.lang
  // (or the lang given to load_lab, as --lang does); a bad table is an error at its line.
  {
    std::string text = kGood;
    text.replace(text.find("title = \"Demo\""), 14,
                 "lang = \"fr\"\nlanguages = [\"en\", \"fr\"]\ntitle = { en = \"Demo\", fr = \"Démo\" }");
    text.replace(text.find("points = 3.0"), 12, "points = 3.0\nhint = { en = \"Normalise.\", fr = \"Normalisez.\" }");
    const fs::path dir = make_lab(base, "bilingual", text);
    Lab fr = load_lab(dir);
    EXPECT(fr.lang == Lang::fr && fr.title == "Démo" && fr.checks[0].hint == "Normalisez.", "[lab] lang = fr: '{}' '{}'",
           fr.title, fr.checks[0].hint);
    EXPECT(fr.languages.size() == 2 && fr.languages[0] == Lang::fr, "the lab's own language first");
    EXPECT(fr.untranslated.empty(), "every text is a table: {}", fmt::join(fr.untranslated, "; "));
    Lab en = load_lab(dir, Lang::en);
    EXPECT(en.lang == Lang::en && en.title == "Demo" && en.checks[0].hint == "Normalise.", "--lang en: '{}' '{}'",
           en.title, en.checks[0].hint);
    // A plain string in a lab of two languages loads, and is listed as untranslated with its line.
    std::string plain = text;
    plain.replace(plain.find("hint = {"), plain.find("\n", plain.find("hint = {")) - plain.find("hint = {"),
                  "hint = \"Normalise.\"");
    Lab p = load_lab(make_lab(base, "plain_in_bilingual", plain));
    EXPECT(p.untranslated.size() == 1 && p.untranslated[0].find("lab.toml:52: 'hint' in [[checks]]") != std::string::npos,
           "untranslated: {}", fmt::join(p.untranslated, "; "));
  }
  expect_error(base, "lang_unknown", "title = \"Demo\"", "lang = \"de\"\ntitle = \"Demo\"",
               {"'de' is not a language code", "en, fr"}, 3);
  expect_error(base, "lang_not_declared", "title = \"Demo\"", "lang = \"fr\"\nlanguages = [\"en\"]\ntitle = \"Demo\"",
               {"'fr' is not one of [lab] languages", "add it there"}, 3);
  expect_error(base, "text_missing_language", "title = \"Demo\"",
               "lang = \"fr\"\nlanguages = [\"en\", \"fr\"]\ntitle = { fr = \"Démo\" }",
               {"'title' in [lab] has no en text", "languages = [\"fr\", \"en\"]", "title = { en = "}, 5);
  expect_error(base, "text_unknown_code", "points = 3.0",
               "points = 3.0\nhint = { en = \"Normalise.\", fr = \"Normalisez.\", de = \"Normalisieren.\" }",
               {"'de' in 'hint' of [[checks]] is not a language code", "en, fr"}, 50);
  expect_error(base, "text_undeclared_language", "points = 3.0", "points = 3.0\nhint = { en = \"a\", fr = \"b\" }",
               {"the lab's languages do not include fr", "[lab] languages"}, 50);
  expect_error(base, "text_empty", "title = \"Demo\"", "languages = [\"en\", \"fr\"]\ntitle = { en = \"Demo\", fr = \"\" }",
               {"'title.fr' in [lab] must be a non-empty string"}, 4);
  expect_error(base, "text_wrong_type", "title = \"Demo\"", "title = 3", {"must be a string or a table of languages"}, 3);

  // A missing lab.toml names the folder.
  try {
    load_lab(base / "nowhere");
    EXPECT(false, "missing lab loaded");
  } catch (const InputError& e) {
    EXPECT(std::string(e.located()).find("nowhere") != std::string::npos, "missing: {}", e.located());
  }

  // A stress check (compare = "stress"): linked to its [[stress]], one view per input value; what
  // it cannot take, or a stress it cannot grade, is named at the check's line.
  const std::string stress_table = R"(
[[stress]]
name = "shade_stress"
exercise = "shade"
program = "surface"
finite_max = 1.0
inputs = [{ kind = "uniform", name = "height_scale", values = [0.0, 1.0, 10.0] }, { kind = "polar_deg", values = [0.0, 89.9] }]
)";
  const std::string stress_check = R"(
[[checks]]
name = "shade_stable"
exercise = "shade"
compare = "stress"
stress = "shade_stress"
points = 0.5
)";
  Lab stressed = load_lab(make_lab(base, "stress_check", kGood + stress_table + stress_check));
  EXPECT(stressed.checks.size() == 2, "stress check read");
  if (stressed.checks.size() == 2) {
    const CheckSpec& c = stressed.checks[1];
    EXPECT(c.compare == "stress" && c.stress == "shade_stress" && c.program == "surface" && c.points == 0.5,
           "stress check linked: {} {} {}", c.compare, c.stress, c.program);
    EXPECT(c.resolution && (*c.resolution)[0] == 16 && (*c.resolution)[1] == 16, "stress check resolution 16x16");
    std::vector<ViewInstance> views = expand_views(stressed, c, 1);
    EXPECT(views.size() == 5, "one view per input value: {}", views.size());
    if (views.size() == 5) {
      EXPECT(views[2].name == "height_scale = 10" && views[2].uniforms["height_scale"].get<double>() == 10.0,
             "uniform input view: {} {}", views[2].name, views[2].uniforms.dump());
      EXPECT(views[4].name == "view angle (deg) = 89.9", "polar input view: {}", views[4].name);
    }
  }
  auto expect_stress_error = [&](const std::string& name, const std::string& text, const std::string& needle) {
    try {
      load_lab(make_lab(base, name, kGood + text));
      EXPECT(false, "{}: loaded without error", name);
    } catch (const InputError& e) {
      EXPECT(e.located().find(needle) != std::string::npos, "{}: message lacks '{}': {}", name, needle, e.located());
      EXPECT(e.located().find("lab.toml:") != std::string::npos, "{}: no file:line: {}", name, e.located());
    }
  };
  expect_stress_error("stress_unknown", stress_table + stress_check.substr(0, stress_check.find("stress = ")) +
                                            "stress = \"shade_stres\"\n", "no [[stress]] named 'shade_stres'");
  expect_stress_error("stress_views", stress_table + stress_check + "views = [\"front\"]\n",
                      "a stress check takes no 'views'");
  expect_stress_error("stress_no_stress", stress_check.substr(0, stress_check.find("stress = ")),
                      "'stress'");
  std::string define_stress = stress_table;
  define_stress.replace(define_stress.find("kind = \"uniform\", name = \"height_scale\""),
                        std::string("kind = \"uniform\", name = \"height_scale\"").size(), "kind = \"define\", name = \"STEPS\"");
  expect_stress_error("stress_define", define_stress + stress_check, "sweeps uniforms or polar_deg only");

  fs::remove_all(base);
  if (failures == 0) fmt::print("all lab.toml checks passed\n");
  return failures == 0 ? 0 : 1;
}
