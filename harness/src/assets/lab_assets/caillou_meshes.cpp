// The caillou lab's meshes: the bumpy pebble (an ellipsoid) and the water plane above it.
#include <cmath>
#include <fmt/format.h>
#include <glm/gtc/constants.hpp>

#include "assets/noise.hpp"
#include "assets/lab_assets/lab_assets.hpp"
#include "assets/mesh_builders.hpp"
#include "assets/params.hpp"
#include "shadelab/error.hpp"

namespace shadelab::assets_detail {

using nlohmann::json;

namespace {

Mesh make_ellipsoid(const json& p) {
  std::string owner = "mesh generator 'ellipsoid'";
  auto radii_param = param_vec3(p, "radii");
  glm::vec3 radii(radii_param[0], radii_param[1], radii_param[2]);
  if (!(radii.x > 0 && radii.y > 0 && radii.z > 0))
    throw InputError(fmt::format("{}: radii must be positive, got [{}, {}, {}]", owner, radii.x, radii.y, radii.z));
  float bumpiness = float(param_number(p, "bumpiness"));
  int segments = checked_count(p, "segments", owner, 3, 4096);
  int rings = checked_count(p, "rings", owner, 2, 4096);
  std::uint32_t seed = seed_of(p);
  // Low-frequency bumps: three plane waves over the unit direction with hashed axes and phases,
  // smooth on the sphere (no seam, no pole artefact).
  glm::vec3 wave_axis[3];
  float wave_phase[3];
  for (int w = 0; w < 3; ++w) {
    std::uint32_t h = hash_combine(seed, std::uint32_t(w));
    glm::vec3 axis(unit_float(h) * 2 - 1, unit_float(hash_u32(h)) * 2 - 1, unit_float(hash_u32(h + 7)) * 2 - 1);
    if (glm::length(axis) < 1e-3f) axis = glm::vec3(0, 1, 0);
    wave_axis[w] = glm::normalize(axis) * (1.5f + 0.75f * float(w));  // long waves: a pebble, not a lump
    wave_phase[w] = 6.2831853f * unit_float(hash_u32(h + 13));
  }
  float flatness = float(param_number(p, "flatness"));
  float taper = float(param_number(p, "taper"));
  if (!(flatness >= 1.0f && flatness <= 8.0f))
    throw InputError(fmt::format("{}: flatness must be in [1, 8] (2 = an ellipsoid), got {}", owner, flatness));
  if (!(std::fabs(taper) < 0.5f)) throw InputError(fmt::format("{}: taper must be in (-0.5, 0.5), got {}", owner, taper));
  auto surface = [&](glm::vec3 direction) {
    float bump = 0.0f;
    for (int w = 0; w < 3; ++w) bump += std::sin(glm::dot(wave_axis[w], direction) + wave_phase[w]) / 3.0f;
    // A worn river pebble: a superellipsoid (flatness > 2 flattens its faces, rounds its rim),
    // one end a little fuller than the other (taper along x), gentle irregularity.
    float norm = std::pow(std::pow(std::fabs(direction.x), flatness) + std::pow(std::fabs(direction.y), flatness) +
                              std::pow(std::fabs(direction.z), flatness),
                          1.0f / flatness);
    glm::vec3 shape = direction / norm;
    shape.y *= 1.0f + taper * direction.x;
    shape.z *= 1.0f + taper * direction.x;
    return radii * shape * (1.0f + bumpiness * bump);
  };
  Mesh mesh;
  auto add_vertex = [&](glm::vec3 direction) {
    Vertex vertex;
    vertex.position = surface(direction);
    vertex.uv = glm::vec2(0.0f);  // no meaningful parametrisation: the pebble is textured triplanar
    mesh.vertices.push_back(vertex);
  };
  add_vertex({0, -1, 0});  // bottom pole: index 0
  for (int k = 1; k < rings; ++k) {
    float polar = glm::pi<float>() * (1.0f - float(k) / float(rings));
    for (int i = 0; i < segments; ++i) {
      float azimuth = 2.0f * glm::pi<float>() * float(i) / float(segments);
      add_vertex({std::sin(polar) * std::sin(azimuth), std::cos(polar), std::sin(polar) * std::cos(azimuth)});
    }
  }
  add_vertex({0, 1, 0});  // top pole
  std::uint32_t top = std::uint32_t(mesh.vertices.size() - 1);
  auto ring_vertex = [&](int k, int i) { return std::uint32_t(1 + (k - 1) * segments + (i % segments)); };
  for (int i = 0; i < segments; ++i) mesh.indices.insert(mesh.indices.end(), {0, ring_vertex(1, i + 1), ring_vertex(1, i)});
  for (int k = 1; k + 1 < rings; ++k)
    for (int i = 0; i < segments; ++i) {
      std::uint32_t a = ring_vertex(k, i), b = ring_vertex(k, i + 1), c = ring_vertex(k + 1, i + 1), d = ring_vertex(k + 1, i);
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  for (int i = 0; i < segments; ++i)
    mesh.indices.insert(mesh.indices.end(), {ring_vertex(rings - 1, i), ring_vertex(rings - 1, i + 1), top});
  // Normals of the bumpy surface itself: area-weighted face normals (the cross product's length).
  std::vector<glm::vec3> normals(mesh.vertices.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    glm::vec3 p0 = mesh.vertices[mesh.indices[t]].position, p1 = mesh.vertices[mesh.indices[t + 1]].position,
              p2 = mesh.vertices[mesh.indices[t + 2]].position;
    glm::vec3 face = glm::cross(p1 - p0, p2 - p0);
    for (int c = 0; c < 3; ++c) normals[mesh.indices[t + c]] += face;
  }
  for (std::size_t v = 0; v < normals.size(); ++v) mesh.vertices[v].normal = glm::normalize(normals[v]);
  compute_tangents(mesh);
  return mesh;
}

Mesh make_water_plane(const json& p) {
  std::string owner = "mesh generator 'water_plane'";
  float size = checked_positive(p, "size", owner);
  float height = float(param_number(p, "height"));
  int subdivisions = checked_count(p, "subdivisions", owner, 1, 4096);
  // v runs toward -z so that (T, B, N) = (+x, -z, +y) is right-handed and the plane faces +y.
  return grid_mesh(subdivisions, subdivisions, 1.0f, {0, 1, 0},
                   [&](float u, float v) { return glm::vec3((u - 0.5f) * size, height, (0.5f - v) * size); });
}

}  // namespace

void add_caillou_meshes(MeshTable& table) {
  add_mesh_generator(table, "ellipsoid",
      json{{"radii", {1.0, 0.55, 0.8}}, {"bumpiness", 0.025}, {"flatness", 2.3}, {"taper", 0.08}, {"segments", 96},
           {"rings", 48}, {"seed", 13}},
      "Closed river pebble centred at the origin: a superellipsoid of radii [rx, ry, rz] and exponent flatness "
      "(2 = an ellipsoid; larger flattens the faces and rounds the rim), fuller toward +x by taper (y and z "
      "scaled by 1 + taper * x), with smooth long-wave bumps of relative amplitude bumpiness; normals from the "
      "surface; uv = 0 (texture it triplanar).",
      make_ellipsoid, 2);
  add_mesh_generator(table, "water_plane", json{{"size", 4.0}, {"height", 0.0}, {"subdivisions", 64}},
      "Square in the xz plane facing +y at y = height, side size, subdivisions^2 cells; u along +x, v along -z "
      "(0..1).",
      make_water_plane);
}

}  // namespace shadelab::assets_detail
