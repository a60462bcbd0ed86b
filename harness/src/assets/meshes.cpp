// The mesh generator table (generic quad and fullscreen here, the labs' own from lab_assets/), the
// helpers generators share, and tangent computation.
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <glm/gtc/constants.hpp>

#include "assets/lab_assets/lab_assets.hpp"
#include "assets/mesh_builders.hpp"
#include "assets/params.hpp"
#include "shadelab/assets.hpp"
#include "shadelab/error.hpp"

namespace shadelab {

using nlohmann::json;
using namespace assets_detail;

namespace assets_detail {

void add_mesh_generator(MeshTable& table, std::string name, json defaults, std::string description,
                        MeshGenerator generate, int version) {
  table.emplace(name, MeshGeneratorImpl{{name, std::move(defaults), std::move(description), version}, std::move(generate)});
}

int checked_count(const json& p, const char* key, const std::string& owner, int minimum, int maximum) {
  int value = param_int(p, key);
  if (value < minimum || value > maximum)
    throw InputError(fmt::format("{}: {} = {} out of range ({} to {})", owner, key, value, minimum, maximum));
  return value;
}
float checked_positive(const json& p, const char* key, const std::string& owner) {
  double value = param_number(p, key);
  if (!(value > 0.0)) throw InputError(fmt::format("{}: {} must be positive, got {}", owner, key, value));
  return float(value);
}

// A (columns+1) x (rows+1) grid of vertices; `place(u, v)` gives the position. Triangles (a, b, c),
// (a, c, d) run counter-clockwise when d(place)/du x d(place)/dv points to the front.
Mesh grid_mesh(int columns, int rows, float uv_scale, glm::vec3 normal, const std::function<glm::vec3(float, float)>& place) {
  Mesh mesh;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= columns; ++i) {
      float u = float(i) / float(columns), v = float(j) / float(rows);
      Vertex vertex;
      vertex.position = place(u, v);
      vertex.normal = normal;
      vertex.uv = glm::vec2(u, v) * uv_scale;
      mesh.vertices.push_back(vertex);
    }
  auto index = [&](int i, int j) { return std::uint32_t(j * (columns + 1) + i); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  compute_tangents(mesh);
  return mesh;
}

}  // namespace assets_detail

namespace {

Mesh make_quad(const json& p) {
  std::string owner = "mesh generator 'quad'";
  float size = checked_positive(p, "size", owner);
  int subdivisions = checked_count(p, "subdivisions", owner, 1, 4096);
  float uv_scale = float(param_number(p, "uv_scale"));
  return grid_mesh(subdivisions, subdivisions, uv_scale, {0, 0, 1},
                   [&](float u, float v) { return glm::vec3((u - 0.5f) * size, (v - 0.5f) * size, 0.0f); });
}

Mesh make_fullscreen(const json&) {
  return grid_mesh(1, 1, 1.0f, {0, 0, 1}, [](float u, float v) { return glm::vec3(2.0f * u - 1.0f, 2.0f * v - 1.0f, 0.0f); });
}

MeshTable build_mesh_table() {
  MeshTable table;
  auto add = [&](std::string name, json defaults, std::string description, MeshGenerator fn) {
    add_mesh_generator(table, std::move(name), std::move(defaults), std::move(description), std::move(fn));
  };
  add("quad", json{{"size", 2.0}, {"subdivisions", 1}, {"uv_scale", 1.0}},
      "Square in the xy plane facing +z, side `size` centred at the origin, subdivisions^2 cells; uv (0,0) "
      "bottom-left to (uv_scale, uv_scale) top-right; tangent +x, bitangent +y.",
      make_quad);
  add("fullscreen", json::object(), "Two triangles covering clip space [-1,1]^2 at z = 0, uv 0..1 (probe programs).",
      make_fullscreen);
  // The bundled labs' own meshes (the can, the pebble, the water plane): lab_assets/.
  add_lab_meshes(table);
  return table;
}

const MeshTable& mesh_table() {
  static const MeshTable table = build_mesh_table();
  return table;
}

}  // namespace

const std::map<std::string, MeshGeneratorInfo>& mesh_generators() {
  static const std::map<std::string, MeshGeneratorInfo> infos = [] {
    std::map<std::string, MeshGeneratorInfo> out;
    for (const auto& [name, impl] : mesh_table()) out.emplace(name, impl.info);
    return out;
  }();
  return infos;
}

Mesh generate_mesh(const std::string& generator, const json& params) {
  const auto& table = mesh_table();
  auto it = table.find(generator);
  if (it == table.end()) {
    std::string known;
    for (const auto& [name, impl] : table) known += (known.empty() ? "" : ", ") + name;
    throw InputError(fmt::format("unknown mesh generator '{}'; known generators: {}", generator, known));
  }
  json merged = merge_params(fmt::format("mesh generator '{}'", generator), it->second.info.defaults, params);
  return it->second.generate(merged);
}

void compute_tangents(Mesh& mesh) {
  std::size_t count = mesh.vertices.size();
  std::vector<glm::dvec3> tangents(count, glm::dvec3(0.0)), bitangents(count, glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    if (i0 >= count || i1 >= count || i2 >= count)
      throw InternalError(fmt::format("compute_tangents: triangle {} indexes past the {} vertices", t / 3, count));
    const Vertex &v0 = mesh.vertices[i0], &v1 = mesh.vertices[i1], &v2 = mesh.vertices[i2];
    glm::dvec3 dp1 = glm::dvec3(v1.position - v0.position), dp2 = glm::dvec3(v2.position - v0.position);
    double s1 = double(v1.uv.x) - v0.uv.x, t1 = double(v1.uv.y) - v0.uv.y;
    double s2 = double(v2.uv.x) - v0.uv.x, t2 = double(v2.uv.y) - v0.uv.y;
    double r = s1 * t2 - s2 * t1;
    if (std::abs(r) < 1e-14) continue;  // degenerate uv triangle: no uv direction to follow
    glm::dvec3 tangent = (t2 * dp1 - t1 * dp2) / r;
    glm::dvec3 bitangent = (s1 * dp2 - s2 * dp1) / r;
    for (std::uint32_t i : {i0, i1, i2}) {
      tangents[i] += tangent;
      bitangents[i] += bitangent;
    }
  }
  for (std::size_t v = 0; v < count; ++v) {
    glm::dvec3 n = glm::dvec3(mesh.vertices[v].normal);
    double n_length = glm::length(n);
    n = n_length > 0.0 ? n / n_length : glm::dvec3(0, 0, 1);
    glm::dvec3 t = tangents[v] - n * glm::dot(n, tangents[v]);
    double w = 1.0;
    if (glm::length(t) < 1e-12) {
      // No usable uv gradient: any unit vector orthogonal to the normal keeps the frame valid.
      glm::dvec3 axis = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
      t = axis - n * glm::dot(n, axis);
    } else if (glm::dot(glm::cross(n, t), bitangents[v]) < 0.0) {
      w = -1.0;
    }
    mesh.vertices[v].tangent = glm::vec4(glm::vec3(glm::normalize(t)), float(w));
  }
}

}  // namespace shadelab
