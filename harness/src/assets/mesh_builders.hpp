// What mesh generators share (internal to the assets module): the generator table and its rows,
// checked parameters, and a grid of vertices placed by a function.
#pragma once
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include <glm/glm.hpp>

#include "shadelab/assets.hpp"

namespace shadelab::assets_detail {

using MeshGenerator = std::function<Mesh(const nlohmann::json& params)>;
struct MeshGeneratorImpl {
  MeshGeneratorInfo info;
  MeshGenerator generate;
};
using MeshTable = std::map<std::string, MeshGeneratorImpl>;
// `version`: bump when the generator's output changes (invalidates cached reference renders).
void add_mesh_generator(MeshTable& table, std::string name, nlohmann::json defaults, std::string description,
                        MeshGenerator generate, int version = 1);

// params[key] as an integer in [minimum, maximum], or a positive number; InputError naming `owner`.
int checked_count(const nlohmann::json& p, const char* key, const std::string& owner, int minimum, int maximum);
float checked_positive(const nlohmann::json& p, const char* key, const std::string& owner);

// A (columns+1) x (rows+1) grid of vertices; `place(u, v)` gives the position. Triangles (a, b, c),
// (a, c, d) run counter-clockwise when d(place)/du x d(place)/dv points to the front.
Mesh grid_mesh(int columns, int rows, float uv_scale, glm::vec3 normal, const std::function<glm::vec3(float, float)>& place);

}  // namespace shadelab::assets_detail
