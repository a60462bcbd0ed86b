// Mesh generators: closed and consistently wound where they should be, unit outward normals,
// tangents orthogonal to normals, the quad's and water plane's frames, and input errors.
#include <cstdio>
#include <map>
#include <tuple>

#include <glm/glm.hpp>

#include "assets_test_support.hpp"
#include "shadelab/error.hpp"

using namespace shadelab;
using nlohmann::json;

namespace {

using PositionKey = std::tuple<float, float, float>;

// Welds vertices by exact position, then counts directed edges. Closed and consistently wound
// means every directed edge appears once and its reverse once (so each undirected edge is shared
// by exactly two triangles).
struct EdgeReport {
  std::size_t edges = 0, bad_edges = 0, degenerate_triangles = 0;
};
EdgeReport edge_report(const Mesh& mesh) {
  std::map<PositionKey, int> ids;
  std::vector<int> welded(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const glm::vec3& p = mesh.vertices[v].position;
    welded[v] = ids.emplace(PositionKey{p.x, p.y, p.z}, int(ids.size())).first->second;
  }
  std::map<std::pair<int, int>, int> directed;
  EdgeReport report;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    int a = welded[mesh.indices[t]], b = welded[mesh.indices[t + 1]], c = welded[mesh.indices[t + 2]];
    if (a == b || b == c || a == c) ++report.degenerate_triangles;
    ++directed[{a, b}];
    ++directed[{b, c}];
    ++directed[{c, a}];
  }
  for (const auto& [edge, count] : directed) {
    ++report.edges;
    auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) ++report.bad_edges;
  }
  return report;
}

double signed_volume(const Mesh& mesh) {
  double volume = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    glm::dvec3 a = mesh.vertices[mesh.indices[t]].position, b = mesh.vertices[mesh.indices[t + 1]].position,
               c = mesh.vertices[mesh.indices[t + 2]].position;
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

// Unit normals, unit tangents orthogonal to them, w = +-1, and each triangle's winding agrees with
// its vertex normals (front faces seen from where the normals point).
void check_frames(const Mesh& mesh, const std::string& name) {
  double worst_normal = 0, worst_tangent = 0, worst_dot = 0;
  bool handedness_ok = true, finite = true;
  for (const Vertex& v : mesh.vertices) {
    worst_normal = std::max(worst_normal, std::fabs(double(glm::length(v.normal)) - 1.0));
    glm::vec3 t(v.tangent);
    worst_tangent = std::max(worst_tangent, std::fabs(double(glm::length(t)) - 1.0));
    worst_dot = std::max(worst_dot, std::fabs(double(glm::dot(t, v.normal))));
    handedness_ok = handedness_ok && (v.tangent.w == 1.0f || v.tangent.w == -1.0f);
    finite = finite && std::isfinite(v.position.x + v.position.y + v.position.z + v.uv.x + v.uv.y);
  }
  std::size_t against = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vertex &a = mesh.vertices[mesh.indices[t]], &b = mesh.vertices[mesh.indices[t + 1]], &c = mesh.vertices[mesh.indices[t + 2]];
    glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    if (glm::dot(face, a.normal + b.normal + c.normal) <= 0.0f) ++against;
  }
  std::printf("%-12s %6zu vertices %6zu triangles: max |n|-1 %.2g, |t|-1 %.2g, |t.n| %.2g, wound against normals %zu\n",
              name.c_str(), mesh.vertices.size(), mesh.indices.size() / 3, worst_normal, worst_tangent, worst_dot, against);
  CHECK_MSG(finite && !mesh.indices.empty(), name);
  CHECK_MSG(worst_normal < 1e-5, name);
  CHECK_MSG(worst_tangent < 1e-5, name);
  CHECK_MSG(worst_dot < 1e-5, name);
  CHECK_MSG(handedness_ok, name);
  CHECK_MSG(against == 0, name + ": " + std::to_string(against) + " triangles wound against their normals");
  for (std::uint32_t index : mesh.indices) CHECK_MSG(index < mesh.vertices.size(), name);
}

void check_can() {
  json params = {{"radius", 0.5}, {"height", 1.6}, {"segments", 64}, {"rings", 40}};
  Mesh can = generate_mesh("can", params);
  check_frames(can, "can");
  // Body and handle are each closed (the handle's ends close inside the body).
  EdgeReport edges = edge_report(can);
  CHECK_MSG(edges.bad_edges == 0, std::to_string(edges.bad_edges) + " of " + std::to_string(edges.edges) + " edges");
  CHECK(edges.degenerate_triangles == 0);
  // Outward: positive volume; the straight wall alone (to 70% of the height, rounded-rectangle
  // section 1.0 x 0.6, corner 0.12) is 0.658, the whole jug with its shoulder, cap and handle
  // more, and less than the enclosing box (1.0 x 0.6 x 1.6 = 0.96).
  double volume = signed_volume(can);
  std::printf("can: volume %.4f (wall 0.658, box 0.96)\n", volume);
  CHECK(volume > 0.66 && volume < 0.96);
  // The front face: flat, facing the direction of u = front_u (0.15: angle 54 deg from +z toward
  // +x), its u proportional to arc length (0.76 wide over a perimeter of 2.994).
  glm::vec3 front(std::sin(0.3f * 3.14159265f), 0.0f, std::cos(0.3f * 3.14159265f));
  float v_wall_low = 1, v_wall_high = 0, u_face_low = 1, u_face_high = 0;
  for (const Vertex& v : can.vertices) {
    if (glm::dot(v.normal, front) > 0.99999f && v.position.y > 0.1f && v.position.y < 1.1f) {
      CHECK_NEAR(glm::dot(v.position, front), 0.3, 1e-5);  // the face is the plane at depth 0.3
      v_wall_low = std::min(v_wall_low, v.uv.y);
      v_wall_high = std::max(v_wall_high, v.uv.y);
      u_face_low = std::min(u_face_low, v.uv.x);
      u_face_high = std::max(u_face_high, v.uv.x);
      // Across the face, u follows the position linearly: u - 0.15 = a / perimeter.
      glm::vec3 along(front.z, 0.0f, -front.x);
      CHECK_NEAR(v.uv.x - 0.15, glm::dot(v.position, along) / 2.99398, 2e-4);
    }
    // The bottom's ring meets the fillet (whose normal turns from -y there): below 0.9999.
    if (v.position.y == 0.0f && v.normal.y != 0.0f) CHECK(v.normal.y < -0.9999f);
    if (v.position.y == 1.6f && v.normal.y != 0.0f) CHECK(v.normal.y == 1.0f);
    CHECK(v.uv.x >= 0.0f && v.uv.x <= 1.0f && v.uv.y >= 0.0f && v.uv.y <= 1.0f);
    CHECK_MSG(v.position.y >= 0.0f && v.position.y <= 1.6f, std::to_string(v.position.y));
  }
  std::printf("can: front face u in [%.3f, %.3f], v in [%.3f, %.3f] (label of blend_map defaults: u [0.045, 0.255], v "
              "[0.33, 0.57])\n", u_face_low, u_face_high, v_wall_low, v_wall_high);
  CHECK(u_face_low < 0.045f && u_face_high > 0.255f && v_wall_low < 0.33f && v_wall_high > 0.57f);
  // The seam: every u = 0 vertex has a u = 1 twin with the same position, v and normal (bit for bit).
  std::map<std::tuple<float, float, float, float, float, float, float>, int> seam_ends;
  for (const Vertex& v : can.vertices)
    if (v.uv.x == 0.0f || v.uv.x == 1.0f)
      seam_ends[{v.position.x, v.position.y, v.position.z, v.uv.y, v.normal.x, v.normal.y, v.normal.z}] += v.uv.x == 0.0f ? 1 : 100;
  std::size_t seam_pairs = 0;
  for (const auto& [key, mask] : seam_ends) {
    CHECK_MSG(mask == 101, "seam vertex without an identical twin");
    seam_pairs += mask == 101;
  }
  CHECK(seam_pairs > 30);
  // Tangent follows +u: on the front face it is the face's direction of increasing u.
  glm::vec3 along(front.z, 0.0f, -front.x);
  for (const Vertex& v : can.vertices)
    if (glm::dot(v.normal, front) > 0.99999f && v.position.y > 0.2f && v.position.y < 1.0f) {
      CHECK(glm::dot(glm::vec3(v.tangent), along) > 0.999f && v.tangent.w == 1.0f);
    }
  // A handle rises above the shoulder on the other side of the axis from the neck (the neck and
  // cap stand at a = +0.21 along the face, within 0.16 of it).
  std::size_t handle = 0;
  for (const Vertex& v : can.vertices) handle += v.position.y > 1.45f && glm::dot(v.position, along) < -0.1f;
  CHECK_MSG(handle > 100, std::to_string(handle) + " handle vertices");
}

void check_ellipsoid() {
  Mesh pebble = generate_mesh("ellipsoid", json::object());
  check_frames(pebble, "ellipsoid");
  EdgeReport edges = edge_report(pebble);
  CHECK_MSG(edges.bad_edges == 0, std::to_string(edges.bad_edges) + " bad edges");
  CHECK(edges.degenerate_triangles == 0);
  double volume = signed_volume(pebble), expected = 4.0 / 3.0 * 3.14159265 * 1.0 * 0.55 * 0.8;
  std::printf("ellipsoid: volume %.4f (smooth ellipsoid %.4f)\n", volume, expected);
  // The default pebble is a superellipsoid (flatness 2.3): fuller than the ellipsoid, far from its box (x 1.91).
  CHECK(volume > 1.02 * expected && volume < 1.35 * expected);
  bool outward = true, no_uv = true, bumpy = false;
  for (const Vertex& v : pebble.vertices) {
    outward = outward && glm::dot(v.normal, v.position) > 0.0f;
    no_uv = no_uv && v.uv == glm::vec2(0.0f);
    glm::vec3 q = v.position / glm::vec3(1.0f, 0.55f, 0.8f);
    bumpy = bumpy || std::fabs(glm::length(q) - 1.0f) > 0.01f;
  }
  CHECK(outward);
  CHECK(no_uv);
  CHECK(bumpy);
  Mesh round = generate_mesh("ellipsoid", json{{"flatness", 2.0}, {"taper", 0.0}});
  double round_volume = signed_volume(round);
  std::printf("ellipsoid, flatness 2, no taper: volume %.4f\n", round_volume);
  CHECK(round_volume > 0.95 * expected && round_volume < 1.05 * expected);
  Mesh smooth = generate_mesh("ellipsoid", json{{"bumpiness", 0.0}, {"flatness", 2.0}, {"taper", 0.0}, {"radii", {2.0, 1.0, 1.0}}});
  for (const Vertex& v : smooth.vertices) {
    glm::vec3 q = v.position / glm::vec3(2.0f, 1.0f, 1.0f);
    CHECK(std::fabs(glm::length(q) - 1.0f) < 1e-5f);
  }
}

void check_planes() {
  Mesh quad = generate_mesh("quad", json::object());
  check_frames(quad, "quad");
  CHECK(quad.vertices.size() == 4 && quad.indices.size() == 6);
  for (const Vertex& v : quad.vertices) {
    CHECK(v.tangent == glm::vec4(1, 0, 0, 1));
    CHECK(v.normal == glm::vec3(0, 0, 1));
    CHECK(std::fabs(v.position.x) == 1.0f && std::fabs(v.position.y) == 1.0f && v.position.z == 0.0f);
    CHECK(v.uv == glm::vec2(v.position.x > 0 ? 1.0f : 0.0f, v.position.y > 0 ? 1.0f : 0.0f));
  }
  Mesh tiled = generate_mesh("quad", json{{"size", 4.0}, {"subdivisions", 8}, {"uv_scale", 3.0}});
  check_frames(tiled, "quad 8x8");
  CHECK(tiled.vertices.size() == 81 && tiled.indices.size() == 8 * 8 * 6);
  float max_u = 0, max_x = 0;
  for (const Vertex& v : tiled.vertices) {
    max_u = std::max(max_u, v.uv.x);
    max_x = std::max(max_x, v.position.x);
    CHECK(glm::length(glm::vec3(v.tangent) - glm::vec3(1, 0, 0)) < 1e-6f && v.tangent.w == 1.0f);
  }
  CHECK(max_u == 3.0f && max_x == 2.0f);

  Mesh screen = generate_mesh("fullscreen", json::object());
  check_frames(screen, "fullscreen");
  CHECK(screen.indices.size() == 6);
  for (const Vertex& v : screen.vertices) {
    CHECK(std::fabs(v.position.x) == 1.0f && std::fabs(v.position.y) == 1.0f && v.position.z == 0.0f);
    CHECK(v.uv.x == (v.position.x + 1.0f) / 2.0f && v.uv.y == (v.position.y + 1.0f) / 2.0f);
  }

  Mesh water = generate_mesh("water_plane", json{{"height", -0.2}, {"size", 3.0}, {"subdivisions", 16}});
  check_frames(water, "water_plane");
  CHECK(water.vertices.size() == 17 * 17);
  for (const Vertex& v : water.vertices) {
    CHECK(v.position.y == -0.2f && v.normal == glm::vec3(0, 1, 0));
    CHECK(glm::length(glm::vec3(v.tangent) - glm::vec3(1, 0, 0)) < 1e-6f && v.tangent.w == 1.0f);
    CHECK(v.uv.x >= 0 && v.uv.x <= 1 && v.uv.y >= 0 && v.uv.y <= 1);
  }
}

void check_tangent_handedness() {
  // A quad whose uv runs mirrored in u: the bitangent is still +y but the tangent is -x, so w = -1.
  Mesh mirrored = generate_mesh("quad", json::object());
  for (Vertex& v : mirrored.vertices) v.uv.x = 1.0f - v.uv.x;
  compute_tangents(mirrored);
  for (const Vertex& v : mirrored.vertices) CHECK(v.tangent == glm::vec4(-1, 0, 0, -1));
}

void check_errors() {
  CHECK_THROWS_WITH(InputError, generate_mesh("cube", json::object()), "cube", "can", "ellipsoid", "quad", "water_plane");
  CHECK_THROWS_WITH(InputError, generate_mesh("can", json{{"radious", 1.0}}), "radious", "radius", "segments");
  CHECK_THROWS_WITH(InputError, generate_mesh("quad", json{{"size", -1.0}}), "size");
  CHECK_THROWS_WITH(InputError, generate_mesh("can", json{{"segments", 2}}), "segments");
  CHECK_THROWS_WITH(InputError, generate_mesh("can", json{{"depth", 0.15}, {"corner", 0.1}}), "depth", "0.32");
  CHECK_THROWS_WITH(InputError, generate_mesh("can", json{{"corner", 0.4}}), "corner", "depth");
  CHECK_THROWS_WITH(InputError, generate_mesh("ellipsoid", json{{"flatness", 0.5}}), "flatness");
  CHECK_THROWS_WITH(InputError, generate_mesh("ellipsoid", json{{"radii", {1.0, 2.0}}}), "radii");
  for (const auto& [name, info] : mesh_generators()) CHECK_MSG(!info.description.empty() && info.defaults.is_object(), name);
}

}  // namespace

int test_meshes(int, char*[]) {
  check_can();
  check_ellipsoid();
  check_planes();
  check_tangent_handedness();
  check_errors();
  return TEST_RESULT();
}
