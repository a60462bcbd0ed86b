// Reading [viewer] (see config.hpp). Every name is checked against the lab: a misspelt uniform,
// define-less key or unknown view is an error at file:line, never a key that silently does nothing.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <map>
#include <set>
#include <toml++/toml.h>

#include "shadelab/error.hpp"
#include "viewer/config.hpp"

namespace shadelab::viewer {
namespace {

const std::map<std::string, int>& key_table() {
  static const std::map<std::string, int> table = [] {
    std::map<std::string, int> t = {
        {"UP", GLFW_KEY_UP},          {"DOWN", GLFW_KEY_DOWN},          {"LEFT", GLFW_KEY_LEFT},
        {"RIGHT", GLFW_KEY_RIGHT},    {"SPACE", GLFW_KEY_SPACE},        {"TAB", GLFW_KEY_TAB},
        {"ESCAPE", GLFW_KEY_ESCAPE},  {"PAGE_UP", GLFW_KEY_PAGE_UP},    {"PAGE_DOWN", GLFW_KEY_PAGE_DOWN},
        {"HOME", GLFW_KEY_HOME},      {"END", GLFW_KEY_END},            {"ENTER", GLFW_KEY_ENTER},
        {"MINUS", GLFW_KEY_MINUS},    {"EQUAL", GLFW_KEY_EQUAL}};
    for (char c = '0'; c <= '9'; ++c) t[std::string(1, c)] = GLFW_KEY_0 + (c - '0');
    for (char c = 'A'; c <= 'Z'; ++c) t[std::string(1, c)] = GLFW_KEY_A + (c - 'A');
    for (int f = 1; f <= 12; ++f) t[fmt::format("F{}", f)] = GLFW_KEY_F1 + f - 1;
    return t;
  }();
  return table;
}

nlohmann::json to_json(const toml::node& n) {
  if (auto v = n.as_boolean()) return v->get();
  if (auto v = n.as_integer()) return v->get();
  if (auto v = n.as_floating_point()) return v->get();
  if (auto v = n.as_string()) return v->get();
  if (auto a = n.as_array()) {
    nlohmann::json j = nlohmann::json::array();
    for (auto& e : *a) j.push_back(to_json(e));
    return j;
  }
  if (auto t = n.as_table()) {
    nlohmann::json j = nlohmann::json::object();
    for (auto& [k, v] : *t) j[std::string(k.str())] = to_json(v);
    return j;
  }
  return nullptr;
}

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

struct Reader {
  const Lab& lab;
  [[noreturn]] void fail(const toml::node& at, const std::string& what) const {
    throw InputError(what, lab.toml_file, line_of(at));
  }
  void known_keys(const toml::table& t, const std::string& where, std::set<std::string> known) const {
    for (auto& [k, v] : t)
      if (!known.count(std::string(k.str())))
        fail(v, fmt::format("unknown key '{}' in {} (known keys: {})", k.str(), where, fmt::join(known, ", ")));
  }
  void check_uniform(const toml::node& at, const std::string& name, const std::string& where) const {
    if (!lab.uniforms.contains(name) && name != "u_time")
      fail(at, fmt::format("{} names uniform '{}', which [uniforms] does not set (known: {})", where, name,
                           fmt::join(uniform_names(), ", ")));
  }
  std::vector<std::string> uniform_names() const {
    std::vector<std::string> names;
    for (auto& [k, v] : lab.uniforms.items()) names.push_back(k);
    return names;
  }
  nlohmann::json uniform_table(const toml::node& node, const std::string& where, bool numbers_only) const {
    const toml::table* t = node.as_table();
    if (!t) fail(node, fmt::format("{} must be a table of uniform = value", where));
    for (auto& [k, v] : *t) {
      check_uniform(v, std::string(k.str()), where);
      if (numbers_only && !v.is_number()) fail(v, fmt::format("{}: '{}' must be a number", where, k.str()));
    }
    return to_json(node);
  }
  nlohmann::json define_table(const toml::node& node, const std::string& where) const {
    const toml::table* t = node.as_table();
    if (!t) fail(node, fmt::format("{} must be a table of NAME = value", where));
    for (auto& [k, v] : *t)
      if (!v.is_integer() && !v.is_boolean() && !v.is_floating_point())
        fail(v, fmt::format("{}: define '{}' must be a number or a boolean", where, k.str()));
    return to_json(node);
  }
};

}  // namespace

const std::vector<std::string>& reserved_keys() {
  static const std::vector<std::string> keys = {"T", "TAB", "D", "S", "H", "R", "Q", "ESCAPE"};
  return keys;
}

int key_code(const std::string& name) {
  auto it = key_table().find(name);
  return it == key_table().end() ? 0 : it->second;
}

ViewerConfig load_viewer_config(const Lab& lab) {
  ViewerConfig c;
  // Defaults from the checks: the program and view a student sees first when grading.
  if (!lab.checks.empty()) {
    c.program = lab.checks.front().program;
    c.defines = lab.checks.front().defines;
    if (!lab.checks.front().views.empty()) c.view = lab.checks.front().views.front();
  }
  if (c.view.empty() && !lab.views.empty()) c.view = lab.views.begin()->first;
  toml::table root;
  try {
    root = toml::parse_file(lab.toml_file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("TOML syntax error: {}", e.description()), lab.toml_file,
                     static_cast<int>(e.source().begin.line));
  }
  const toml::node* node = root.get("viewer");
  if (!node) return c;
  Reader r{lab};
  const toml::table* t = node->as_table();
  if (!t) r.fail(*node, "[viewer] must be a table");
  r.known_keys(*t, "[viewer]", {"program", "view", "size", "defines", "uniforms", "time_uniform", "playing", "params", "keys"});
  if (auto v = t->get("program")) {
    if (!v->is_string()) r.fail(*v, "[viewer] program must be a string");
    c.program = v->as_string()->get();
    bool found = false;
    for (auto& d : lab.draws) found = found || d.program == c.program;
    if (!found) r.fail(*v, fmt::format("[viewer] program '{}' has no [[draws]]", c.program));
  }
  if (auto v = t->get("view")) {
    if (!v->is_string()) r.fail(*v, "[viewer] view must be a string");
    c.view = v->as_string()->get();
    if (!lab.views.count(c.view)) r.fail(*v, fmt::format("[viewer] view '{}' is not a [views] table", c.view));
  }
  if (auto v = t->get("size")) {
    auto* a = v->as_array();
    if (!a || a->size() != 2 || !a->get(0)->is_integer() || !a->get(1)->is_integer())
      r.fail(*v, "[viewer] size must be [width, height] in pixels");
    for (int i = 0; i < 2; ++i) {
      c.size[std::size_t(i)] = int(a->get(std::size_t(i))->as_integer()->get());
      if (c.size[std::size_t(i)] < 16 || c.size[std::size_t(i)] > 4096) r.fail(*v, "[viewer] size: 16 to 4096 pixels each");
    }
  }
  if (auto v = t->get("defines")) c.defines = r.define_table(*v, "[viewer] defines");
  if (auto v = t->get("uniforms")) c.uniforms = r.uniform_table(*v, "[viewer] uniforms", false);
  if (auto v = t->get("time_uniform")) {
    if (!v->is_string()) r.fail(*v, "[viewer] time_uniform must be a string");
    c.time_uniform = v->as_string()->get();
    r.check_uniform(*v, c.time_uniform, "[viewer] time_uniform");
  }
  if (auto v = t->get("playing")) {
    if (!v->is_boolean()) r.fail(*v, "[viewer] playing must be true or false");
    c.playing = v->as_boolean()->get();
  }
  if (auto v = t->get("params")) {
    auto* p = v->as_table();
    if (!p) r.fail(*v, "[viewer] params must be a table of uniform = [min, max]");
    for (auto& [k, range] : *p) {
      std::string name(k.str());
      r.check_uniform(range, name, "[viewer] params");
      auto* a = range.as_array();
      if (!a || a->size() != 2 || !a->get(0)->is_number() || !a->get(1)->is_number())
        r.fail(range, fmt::format("[viewer] params: '{}' must be [min, max]", name));
      Slider s{name, a->get(0)->value<double>().value(), a->get(1)->value<double>().value()};
      if (!(s.min < s.max)) r.fail(range, fmt::format("[viewer] params: '{}' needs min < max", name));
      c.sliders.push_back(s);
    }
  }
  if (auto v = t->get("keys")) {
    auto* a = v->as_array();
    if (!a || !a->is_array_of_tables()) r.fail(*v, "[[viewer.keys]] must be an array of tables");
    std::map<std::string, int> seen;
    for (auto& e : *a) {
      const toml::table& kt = *e.as_table();
      r.known_keys(kt, "[[viewer.keys]]", {"key", "label", "defines", "uniforms", "add", "variants", "toggle"});
      KeyBinding k;
      k.line = line_of(e);
      auto key = kt.get("key");
      if (!key || !key->is_string()) r.fail(e, "[[viewer.keys]] needs key = \"NAME\" (\"1\", \"UP\", \"SPACE\", ...)");
      k.key = key->as_string()->get();
      for (auto& reserved : reserved_keys())
        if (k.key == reserved)
          r.fail(*key, fmt::format("key '{}' is the viewer's own (reserved: {})", k.key, fmt::join(reserved_keys(), ", ")));
      k.code = key_code(k.key);
      if (!k.code) r.fail(*key, fmt::format("unknown key name '{}' (use 0-9, A-Z, F1-F12, UP, DOWN, LEFT, RIGHT, SPACE, "
                                            "PAGE_UP, PAGE_DOWN, HOME, END, ENTER, MINUS, EQUAL)", k.key));
      if (seen.count(k.key))
        r.fail(*key, fmt::format("key '{}' is bound twice (also at line {})", k.key, seen[k.key]));
      seen[k.key] = k.line;
      if (auto l = kt.get("label"); l && l->is_string()) {
        k.label = l->as_string()->get();
      } else if (l && l->is_table()) {
        // { fr = "…", en = "…" } as lab.toml's other texts: every language of the lab, none other.
        std::map<Lang, std::string> texts;
        for (auto&& [code, value] : *l->as_table()) {
          std::optional<Lang> lang = parse_lang(code.str());
          if (!lang || std::find(lab.languages.begin(), lab.languages.end(), *lang) == lab.languages.end() ||
              !value.is_string() || value.as_string()->get().empty())
            r.fail(value, fmt::format("'{}' in key '{}' label: use a non-empty text for each of the lab's languages "
                                      "([lab] languages)", std::string(code.str()), k.key));
          texts[*lang] = value.as_string()->get();
        }
        for (Lang lang : lab.languages)
          if (!texts.count(lang))
            r.fail(*l, fmt::format("key '{}' label has no {} text: write label = {{ fr = \"…\", en = \"…\" }}", k.key,
                                   lang_code(lang)));
        k.label = texts.count(lab.lang) ? texts[lab.lang] : texts[lab.languages.front()];
      } else r.fail(e, fmt::format("[[viewer.keys]] '{}' needs a label (the H key list and the panel show it)", k.key));
      if (auto d = kt.get("defines")) k.defines = r.define_table(*d, fmt::format("key '{}' defines", k.key));
      if (auto u = kt.get("uniforms")) k.uniforms = r.uniform_table(*u, fmt::format("key '{}' uniforms", k.key), false);
      if (auto u = kt.get("add")) k.add = r.uniform_table(*u, fmt::format("key '{}' add", k.key), true);
      if (auto vs = kt.get("variants")) {
        auto* va = vs->as_array();
        if (!va) r.fail(*vs, fmt::format("key '{}' variants must be an array of [[variants]] names", k.key));
        for (auto& n : *va) {
          if (!n.is_string() || !lab.find_variant(n.as_string()->get()))
            r.fail(n, fmt::format("key '{}': no [[variants]] named {}", k.key, to_json(n).dump()));
          k.variants.push_back(n.as_string()->get());
        }
      }
      if (auto tg = kt.get("toggle")) {
        if (!tg->is_boolean()) r.fail(*tg, "toggle must be true or false");
        k.toggle = tg->as_boolean()->get();
      }
      if (k.defines.empty() && k.uniforms.empty() && k.add.empty() && k.variants.empty())
        r.fail(e, fmt::format("key '{}' changes nothing: give defines, uniforms, add or variants", k.key));
      if (k.toggle && !k.add.empty()) r.fail(e, fmt::format("key '{}': a toggle cannot add", k.key));
      c.keys.push_back(std::move(k));
    }
  }
  return c;
}

}  // namespace shadelab::viewer
