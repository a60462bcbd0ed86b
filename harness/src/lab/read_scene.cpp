// Readers of the scene tables: [lab], [light], [uniforms], [meshes.*], [textures.*], [[draws]].
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "lab/readers.hpp"

namespace shadelab::lab_detail {
namespace fs = std::filesystem;

namespace {

// Names of a generator's parameters (the keys of its defaults).
std::vector<std::string> keys_of(const nlohmann::json& object) {
  std::vector<std::string> out;
  for (auto& [k, _] : object.items()) out.push_back(k);
  return out;
}

// A generator's parameters must be ones it has: a typo would otherwise fall back to the default.
void check_generator_params(TableReader& r, const std::string& kind, const std::string& generator,
                            const nlohmann::json& defaults, const nlohmann::json& params) {
  const std::vector<std::string> names = keys_of(defaults);
  for (auto& [p, _] : params.items())
    if (!defaults.contains(p))
      r.fail("params", fmt::format("{} generator '{}' has no parameter '{}'{} (known: {})", kind, generator, p,
                                   did_you_mean(p, names), fmt::join(names, ", ")));
}

glm::mat4 read_model(TableReader& parent) {
  const toml::table* t = parent.table("model");
  if (!t) return glm::mat4(1.0f);
  TableReader r(*t, parent.file(), "model");
  glm::vec3 translate = r.vec3("translate", glm::vec3(0));
  glm::vec3 rotate = r.vec3("rotate_deg", glm::vec3(0));
  glm::vec3 scale = r.vec3("scale", glm::vec3(1));
  r.finish();
  glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
  m = glm::rotate(m, glm::radians(rotate.z), {0, 0, 1});
  m = glm::rotate(m, glm::radians(rotate.y), {0, 1, 0});
  m = glm::rotate(m, glm::radians(rotate.x), {1, 0, 0});
  return glm::scale(m, scale);
}

// layers_from = { uniform = "u_time", rate = 16.0 | "caustic_fps" }
void read_layers_from(TableReader& parent, const Lab& lab, TextureSpec& s) {
  const toml::table* lf = parent.table("layers_from");
  if (!lf) return;
  TableReader lr(*lf, parent.file(), fmt::format("[textures.{}].layers_from", s.name));
  s.layers_uniform = lr.str("uniform", {}, true);
  check_uniform_name_at(lab, s.layers_uniform, {}, fmt::format("{} 'uniform'", lr.where()), lr.line("uniform"));
  // The rate is a number, or the name of the uniform the shader reads it from: then the
  // frames uploaded follow `--set caustic_fps=8` as the shader's frame index does.
  if (const toml::node* rate = lr.node("rate"); rate && rate->is_string()) {
    s.layers_rate_uniform = lr.str("rate");
    check_uniform_name_at(lab, s.layers_rate_uniform, {}, fmt::format("{} 'rate'", lr.where()), lr.line("rate"));
    if (!lab.uniforms.contains(s.layers_rate_uniform) || !lab.uniforms[s.layers_rate_uniform].is_number())
      lr.fail("rate", fmt::format("names '{}', which [uniforms] must give a number (it is the frame rate the "
                                  "shader reads)", s.layers_rate_uniform));
  } else {
    s.layers_rate = lr.num("rate", 1.0);
  }
  lr.finish();
}

}  // namespace

void read_lab_table(TableReader& top, Lab& lab, std::optional<Lang> lang_override) {
  const toml::table* t = top.table("lab");
  if (!t) throw InputError("missing [lab] table (name, title, resolution)", top.file(), 1);
  TableReader r(*t, top.file(), "[lab]");
  lab.name = r.str("name", {}, true);
  // The languages first: the title is the first text read in them.
  const std::string code = r.str("lang", "en");
  std::optional<Lang> lang = parse_lang(code);
  if (!lang) r.fail("lang", fmt::format("'{}' is not a language code: use one of {}", code, lang_codes()));
  lab.languages = {*lang};
  if (r.node("languages")) {
    lab.languages.clear();
    for (const std::string& c : r.strings("languages")) {
      std::optional<Lang> l = parse_lang(c);
      if (!l) r.fail("languages", fmt::format("'{}' is not a language code: use one of {}", c, lang_codes()));
      if (std::find(lab.languages.begin(), lab.languages.end(), *l) != lab.languages.end())
        r.fail("languages", fmt::format("'{}' is listed twice", c));
      lab.languages.push_back(*l);
    }
    if (std::find(lab.languages.begin(), lab.languages.end(), *lang) == lab.languages.end())
      r.fail("lang", fmt::format("'{}' is not one of [lab] languages ({}): add it there", code,
                                 lab_language_list(lab)));
    // The lab's default language first: a text missing the --lang language falls back to it.
    std::stable_partition(lab.languages.begin(), lab.languages.end(), [&](Lang l) { return l == *lang; });
  }
  lab.lang = lang_override.value_or(*lang);
  lab.title = lab_text(r, lab, "title", lab.name);
  lab.resolution = read_resolution(r, {128, 128});
  auto cc = r.numbers("clear_color", 4, 4, {0, 0, 0, 1});
  lab.clear_color = {cc[0], cc[1], cc[2], cc[3]};
  r.node("description");
  lab.hints = r.str("hints", "diagnosis");
  if (lab.hints != "none" && lab.hints != "diagnosis" && lab.hints != "full")
    r.fail("hints", fmt::format("'{}' is not a hint level: use \"none\" (the verdict only), \"diagnosis\" (also "
                                "the known mistake it looks like) or \"full\" (also the check's hint)",
                                lab.hints));
  for (const std::string& name : r.strings("shared_declarations")) {
    const fs::path path(name);
    if (path.is_absolute() || path.has_parent_path() || !fs::is_regular_file(lab.dir / path))
      r.fail("shared_declarations", fmt::format("'{}' must name a file of the lab folder (bare name)", name));
    lab.shared_declarations.push_back(lab.dir / path);
  }
  r.finish();
  if (lab.name != lab.dir.filename().string())
    throw InputError(fmt::format("[lab] name '{}' must equal the folder name '{}'", lab.name,
                                 lab.dir.filename().string()),
                     top.file(), r.line("name"));
}

void read_light(TableReader& top, Lab& lab) {
  const toml::table* t = top.table("light");
  if (!t) return;
  TableReader r(*t, top.file(), "[light]");
  lab.light_position = r.vec3("position", lab.light_position);
  lab.light_color = r.vec3("color", lab.light_color);
  r.finish();
}

// [uniforms] is the lab's own list of uniform defaults: it is what other names are checked against.
void read_uniforms(TableReader& top, Lab& lab) {
  lab.uniforms = top.json_table("uniforms");
  check_scalar_json(top, "uniforms", lab.uniforms);
}

void read_meshes(TableReader& top, Lab& lab) {
  for_each_named_table(top, "meshes", [&](const std::string& name, TableReader& r) {
    MeshSpec m;
    m.name = name;
    m.generator = r.str("generator");
    m.file = lab_path(r, lab.dir, "file", false);
    m.params = r.json_table("params");
    if (m.generator.empty() == m.file.empty()) r.fail("generator", "give exactly one of 'generator' or 'file'");
    if (!m.generator.empty()) {
      auto it = mesh_generators().find(m.generator);
      if (it == mesh_generators().end()) {
        std::vector<std::string> names;
        for (auto& [n, _] : mesh_generators()) names.push_back(n);
        r.fail("generator", fmt::format("unknown mesh generator '{}'{} (known: {})", m.generator,
                                        did_you_mean(m.generator, names), fmt::join(names, ", ")));
      }
      check_generator_params(r, "mesh", m.generator, it->second.defaults, m.params);
    } else if (!m.params.empty()) {
      r.fail("params", "only a generated mesh takes params (this one is read from 'file')");
    }
    lab.meshes[name] = m;
  });
}

void read_textures(TableReader& top, Lab& lab) {
  for_each_named_table(top, "textures", [&](const std::string& name, TableReader& r) {
    TextureSpec s;
    s.name = name;
    s.request.generator = r.str("generator");
    s.file = lab_path(r, lab.dir, "file", false);
    if (s.request.generator.empty() == s.file.empty()) r.fail("generator", "give exactly one of 'generator' or 'file'");
    s.request.size = r.integer("size", 256, 1, 8192);
    s.request.params = r.json_table("params");
    s.format = r.str("format", "rgba8");
    static const std::set<std::string> formats = {"r8", "r16", "rg8", "rgb8", "rgba8", "srgb8", "srgb8_alpha8",
                                                  "r16f", "rgba16f", "r32f", "rgba32f"};
    if (!formats.count(s.format))
      r.fail("format", fmt::format("unknown format{}; use one of {}",
                                   did_you_mean(s.format, {formats.begin(), formats.end()}), fmt::join(formats, ", ")));
    s.wrap = r.str("wrap", "repeat");
    if (s.wrap != "repeat" && s.wrap != "clamp" && s.wrap != "mirror") r.fail("wrap", "use repeat, clamp or mirror");
    s.filter = r.str("filter", "trilinear");
    if (s.filter != "nearest" && s.filter != "linear" && s.filter != "trilinear")
      r.fail("filter", "use nearest, linear or trilinear");
    read_layers_from(r, lab, s);
    if (!s.request.generator.empty()) {
      auto& gens = texture_generators();
      auto it = gens.find(s.request.generator);
      if (it == gens.end()) {
        std::vector<std::string> names;
        for (auto& [n, _] : gens) names.push_back(n);
        r.fail("generator", fmt::format("unknown texture generator '{}'{} (known: {})", s.request.generator,
                                        did_you_mean(s.request.generator, names), fmt::join(names, ", ")));
      }
      check_generator_params(r, "texture", s.request.generator, it->second.defaults, s.request.params);
    } else if (!s.request.params.empty()) {
      r.fail("params", "only a generated texture takes params (this one is read from 'file')");
    }
    lab.textures[name] = s;
  });
}

void read_draws(TableReader& top, Lab& lab) {
  for_each_array_table(top, "draws", [&](TableReader& r) {
    DrawSpec d;
    d.program = r.str("program", "main");
    d.mesh = r.str("mesh", {}, true);
    if (!lab.meshes.count(d.mesh)) {
      std::vector<std::string> names;
      for (auto& [n, _] : lab.meshes) names.push_back(n);
      r.fail("mesh", fmt::format("no [meshes.{}] is defined{}", d.mesh, did_you_mean(d.mesh, names)));
    }
    d.vertex = lab_path(r, lab.dir, "vertex", true);
    d.fragment = lab_path(r, lab.dir, "fragment", true);
    d.model = read_model(r);
    d.depth_test = r.boolean("depth_test", true);
    d.depth_write = r.boolean("depth_write", true);
    d.blend = r.str("blend", "none");
    if (d.blend != "none" && d.blend != "alpha") r.fail("blend", "use none or alpha");
    d.cull = r.str("cull", "none");
    if (d.cull != "none" && d.cull != "back") r.fail("cull", "use none or back");
    lab.draws.push_back(d);
  });
}

}  // namespace shadelab::lab_detail
