// The bidon lab's detergent can (a jerrycan-like jug): a rounded-rectangular body lofted up to an
// off-centre round neck, a cap, and a handle arching over the shoulder.
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <glm/gtc/constants.hpp>

#include "assets/lab_assets/lab_assets.hpp"
#include "assets/mesh_builders.hpp"
#include "assets/params.hpp"
#include "shadelab/error.hpp"

namespace shadelab::assets_detail {

using nlohmann::json;

namespace {

constexpr float pi = glm::pi<float>();

// Linear interpolation that returns the end points exactly: rings shared by two sections must
// be bit for bit equal, or the welded mesh has cracks.
float lerp_exact(float a, float b, float t) { return t <= 0.0f ? a : (t >= 1.0f ? b : a + (b - a) * t); }

// One horizontal cross-section: a rounded rectangle (half extents along the front face `a` and
// across it `b`, corner radius) around a centre, at height y, scaled about its centre (discs).
// half_a = half_b = corner is a circle (the neck).
struct Ring {
  float centre_a = 0, centre_b = 0, half_a = 0, half_b = 0, corner = 0, y = 0, scale = 1;
};

Ring ring_lerp(const Ring& p, const Ring& q, float t, float y) {
  return {lerp_exact(p.centre_a, q.centre_a, t), lerp_exact(p.centre_b, q.centre_b, t), lerp_exact(p.half_a, q.half_a, t),
          lerp_exact(p.half_b, q.half_b, t),     lerp_exact(p.corner, q.corner, t),     y, 1.0f};
}

// The point at arc-length fraction s of the rounded rectangle, from the middle of the front face
// (b = +half_b) toward +a: u is proportional to arc length, so the label is not stretched.
glm::vec2 ring_point(const Ring& r, float s) {
  float ea = std::max(0.0f, r.half_a - r.corner), eb = std::max(0.0f, r.half_b - r.corner);
  float arc = 0.5f * pi * r.corner;
  float lengths[9] = {ea, arc, 2 * eb, arc, 2 * ea, arc, 2 * eb, arc, ea};
  float perimeter = 4 * ea + 4 * eb + 4 * arc;
  float d = (s - std::floor(s)) * perimeter;
  int piece = 0;
  while (piece < 8 && d > lengths[piece]) d -= lengths[piece++];
  glm::vec2 p;
  auto corner_point = [&](float ca, float cb, float start) {
    float phi = start + (arc > 0 ? d / arc : 0.0f) * 0.5f * pi;  // outward normal angle from +b toward +a
    return glm::vec2(ca + r.corner * std::sin(phi), cb + r.corner * std::cos(phi));
  };
  switch (piece) {
    case 0: p = {d, r.half_b}; break;
    case 1: p = corner_point(ea, eb, 0.0f); break;
    case 2: p = {r.half_a, eb - d}; break;
    case 3: p = corner_point(ea, -eb, 0.5f * pi); break;
    case 4: p = {ea - d, -r.half_b}; break;
    case 5: p = corner_point(-ea, -eb, pi); break;
    case 6: p = {-r.half_a, -eb + d}; break;
    case 7: p = corner_point(-ea, eb, 1.5f * pi); break;
    default: p = {-ea + d, r.half_b}; break;
  }
  return glm::vec2(r.centre_a, r.centre_b) + r.scale * p;
}

// A smooth run of the surface: ring(t) for t in [0, 1] sampled at `count` + 1 rings. Sections
// meet at hard edges (their shared ring is duplicated with each side's normals).
struct Section {
  std::function<Ring(float)> ring;
  int count;
  bool flat = false;  // a disc: normal `flat_normal` everywhere (its centre ring collapses to a point)
  glm::vec3 flat_normal{0.0f};
};

// Local (a, b, y) to mesh space: the front face's outward normal points at u = front_u
// (angle 2 pi u from +z toward +x, the old revolved can's convention), +a along increasing u.
struct Frame {
  glm::vec3 along_a, along_b;
  glm::vec3 operator()(float a, float b, float y) const { return a * along_a + b * along_b + glm::vec3(0, y, 0); }
};

struct Builder {
  Mesh mesh;
  Frame frame;
  int segments;
  float front_u;

  glm::vec3 at(const Ring& ring, float s) const {
    glm::vec2 p = ring_point(ring, s);
    return frame(p.x, p.y, ring.y);
  }

  // Emits the sections as one strip of rings; v = mean arc length along the profile / total.
  void add_body(const std::vector<Section>& sections) {
    std::vector<float> s_of(segments + 1);
    for (int i = 0; i <= segments; ++i) {
      // The seam column (i = segments) reuses column 0's s: identical positions and normals.
      float u = float(i % segments) / float(segments);
      s_of[i] = u - front_u + 1.0f;
    }
    std::vector<std::vector<Ring>> rings(sections.size());
    std::vector<std::vector<double>> lengths(sections.size());
    double total = 0.0;
    Ring previous;
    bool first_ring = true;
    for (std::size_t n = 0; n < sections.size(); ++n) {
      for (int k = 0; k <= sections[n].count; ++k) {
        Ring ring = sections[n].ring(float(k) / float(sections[n].count));
        rings[n].push_back(ring);
        if (!first_ring) {
          double step = 0.0;
          for (int i = 0; i < segments; ++i) step += glm::length(at(ring, s_of[i]) - at(previous, s_of[i]));
          total += step / segments;
        }
        lengths[n].push_back(total);
        previous = ring;
        first_ring = false;
      }
    }
    for (std::size_t n = 0; n < sections.size(); ++n) {
      const Section& section = sections[n];
      std::uint32_t first = std::uint32_t(mesh.vertices.size());
      for (int k = 0; k <= section.count; ++k) {
        float t = float(k) / float(section.count);
        const Ring& ring = rings[n][k];
        for (int i = 0; i <= segments; ++i) {
          Vertex vertex;
          vertex.position = at(ring, s_of[i]);
          if (section.flat) {
            vertex.normal = section.flat_normal;
          } else {
            // Central differences of the continuous surface (one-sided at the section's ends):
            // smooth normals that do not depend on the tessellation.
            const float e = 1e-3f;
            float t0 = std::max(0.0f, t - e), t1 = std::min(1.0f, t + e);
            glm::vec3 along_s = at(ring, s_of[i] + e) - at(ring, s_of[i] - e);
            glm::vec3 along_t = at(section.ring(t1), s_of[i]) - at(section.ring(t0), s_of[i]);
            vertex.normal = glm::normalize(glm::cross(along_s, along_t));
          }
          vertex.uv = glm::vec2(float(i) / float(segments), float(lengths[n][k] / total));
          mesh.vertices.push_back(vertex);
        }
      }
      auto index = [&](int k, int i) { return first + std::uint32_t(k * (segments + 1) + i); };
      for (int k = 0; k < section.count; ++k)
        for (int i = 0; i < segments; ++i) {
          std::uint32_t a = index(k, i), b = index(k, i + 1), c = index(k + 1, i + 1), d = index(k + 1, i);
          // A ring collapsed to a point (a disc's centre): leave out the degenerate triangle.
          if (rings[n][k].scale != 0.0f) mesh.indices.insert(mesh.indices.end(), {a, b, c});
          if (rings[n][k + 1].scale != 0.0f) mesh.indices.insert(mesh.indices.end(), {a, c, d});
        }
    }
  }

  // A tube of elliptic cross-section (radii r_across in the handle's plane, r_side across it)
  // along `centre(t)`, t in [0, 1], closed by a collapsed end ring at each end. uv: u from u0 to
  // u1 along the tube, v from v0 to v1 around it (the blend map's paint at the shoulder).
  void add_tube(const std::function<glm::vec3(float)>& centre, glm::vec3 plane_normal, float r_across, float r_side,
                int along, int around, glm::vec2 u_range, glm::vec2 v_range) {
    std::uint32_t first = std::uint32_t(mesh.vertices.size());
    auto surface = [&](float t, float psi) {
      // End caps: the radius closes as a quarter circle over the last 4% of t.
      const float cap = 0.04f;
      float tc = std::min(std::max(t, cap), 1.0f - cap);
      float edge = t < cap ? (cap - t) / cap : (t > 1.0f - cap ? (t - 1.0f + cap) / cap : 0.0f);
      float closing = edge >= 1.0f ? 0.0f : std::sqrt(1.0f - edge * edge);
      glm::vec3 c = centre(tc), tangent = glm::normalize(centre(tc + 1e-3f) - centre(tc - 1e-3f));
      glm::vec3 side = glm::normalize(plane_normal - tangent * glm::dot(tangent, plane_normal));
      glm::vec3 across = glm::cross(side, tangent);
      float reach = edge * std::max(r_across, r_side);
      glm::vec3 tip = tangent * (t < cap ? -reach : reach);
      return c + tip + closing * (r_across * std::cos(psi) * across + r_side * std::sin(psi) * side);
    };
    for (int k = 0; k <= along; ++k) {
      float t = float(k) / float(along);
      for (int i = 0; i <= around; ++i) {
        float psi = 2.0f * pi * float(i % around) / float(around);
        Vertex vertex;
        vertex.position = surface(t, psi);
        if (k == 0 || k == along) {
          glm::vec3 outward = centre(k == 0 ? 0.0f : 1.0f) - centre(k == 0 ? 0.01f : 0.99f);
          vertex.normal = glm::normalize(outward);  // the collapsed tip (inside the body anyway)
        } else {
          const float e = 1e-3f;
          glm::vec3 along_psi = surface(t, psi + e) - surface(t, psi - e);
          glm::vec3 along_t = surface(std::min(1.0f, t + e), psi) - surface(std::max(0.0f, t - e), psi);
          vertex.normal = glm::normalize(glm::cross(along_psi, along_t));
        }
        vertex.uv = glm::vec2(lerp_exact(u_range.x, u_range.y, t), lerp_exact(v_range.x, v_range.y, float(i) / float(around)));
        mesh.vertices.push_back(vertex);
      }
    }
    auto index = [&](int k, int i) { return first + std::uint32_t(k * (around + 1) + i); };
    for (int k = 0; k < along; ++k)
      for (int i = 0; i < around; ++i) {
        std::uint32_t a = index(k, i), b = index(k, i + 1), c = index(k + 1, i + 1), d = index(k + 1, i);
        if (k > 0) mesh.indices.insert(mesh.indices.end(), {a, b, c});
        if (k + 1 < along) mesh.indices.insert(mesh.indices.end(), {a, c, d});
      }
  }
};

Mesh make_can(const json& p) {
  std::string owner = "mesh generator 'can'";
  float half_a = checked_positive(p, "radius", owner);  // half the width of the front face
  float half_b = checked_positive(p, "depth", owner);   // half the depth, front to back
  float corner = checked_positive(p, "corner", owner);
  float height = checked_positive(p, "height", owner);
  int segments = checked_count(p, "segments", owner, 8, 4096);
  int rings = checked_count(p, "rings", owner, 8, 4096);
  float front_u = float(param_number(p, "front_u"));
  if (corner > std::min(half_a, half_b))
    throw InputError(fmt::format("{}: corner = {} must not exceed radius ({}) or depth ({})", owner, corner, half_a, half_b));
  // The cap (0.32 * radius) stands on the shoulder: a shallower body would leave it overhanging.
  if (half_b < 0.32f * half_a)
    throw InputError(fmt::format("{}: depth = {} is too shallow for the cap; use at least 0.32 * radius = {}", owner, half_b,
                                 0.32f * half_a));

  // Proportions of a detergent jug (fractions of the width and the height): a bottom fillet, the
  // straight body to 70%, an elliptic shoulder up to an off-centre neck at 86%, the cap to the top.
  float fillet = std::min(0.08f * half_a, 0.8f * corner);
  float body_top = 0.70f * height, shoulder_top = 0.86f * height, neck_top = 0.895f * height;
  float neck_radius = 0.26f * half_a, cap_radius = 0.32f * half_a, neck_a = 0.42f * half_a;
  int fillet_rings = std::max(2, rings / 12), body_rings = std::max(2, rings / 2);
  int shoulder_rings = std::max(4, rings - fillet_rings - body_rings);

  Ring body{0, 0, half_a, half_b, corner, 0, 1};
  Ring neck{neck_a, 0, neck_radius, neck_radius, neck_radius, 0, 1};
  Ring cap{neck_a, 0, cap_radius, cap_radius, cap_radius, 0, 1};
  auto with = [](Ring r, float y, float scale = 1.0f) {
    r.y = y;
    r.scale = scale;
    return r;
  };
  auto inset = [&](float delta, float y) {
    return Ring{0, 0, half_a + delta, half_b + delta, corner + delta, y, 1};
  };

  // One smooth run from the bottom edge to the neck: a quarter-circle fillet, the straight wall,
  // then an elliptic shoulder (vertical where it leaves the wall, horizontal where it meets the
  // neck, so the neck stands on a hard edge).
  auto wall = [&](float t) {
    int total = fillet_rings + body_rings + shoulder_rings;
    float x = t * float(total);
    if (x <= float(fillet_rings)) {
      float alpha = 0.5f * pi * (x / float(fillet_rings));
      if (x <= 0.0f) return inset(-fillet, 0.0f);
      return inset(-fillet * (1.0f - std::sin(alpha)), fillet * (1.0f - std::cos(alpha)));
    }
    x -= float(fillet_rings);
    if (x <= float(body_rings)) return with(body, lerp_exact(fillet, body_top, x / float(body_rings)));
    float s = (x - float(body_rings)) / float(shoulder_rings);
    float w = s >= 1.0f ? 1.0f : 1.0f - std::cos(0.5f * pi * s);
    float y = s >= 1.0f ? shoulder_top : body_top + (shoulder_top - body_top) * std::sin(0.5f * pi * s);
    return ring_lerp(body, neck, w, y);
  };
  std::vector<Section> sections;
  sections.push_back({[&](float t) { return with(inset(-fillet, 0.0f), 0.0f, t); }, std::max(2, rings / 16), true,
                      {0, -1, 0}});  // bottom
  sections.push_back({wall, fillet_rings + body_rings + shoulder_rings});
  sections.push_back({[&](float t) { return with(neck, lerp_exact(shoulder_top, neck_top, t)); }, 2});  // neck
  sections.push_back({[&](float t) { return ring_lerp(neck, cap, t, neck_top); }, 1, true, {0, -1, 0}});  // cap underside
  sections.push_back({[&](float t) { return with(cap, lerp_exact(neck_top, height, t)); }, 3});           // cap side
  sections.push_back({[&](float t) { return with(cap, height, 1.0f - t); }, 2, true, {0, 1, 0}});         // cap top

  Builder builder;
  float angle = 2.0f * pi * front_u;
  builder.frame = {glm::vec3(std::cos(angle), 0, -std::sin(angle)), glm::vec3(std::sin(angle), 0, std::cos(angle))};
  builder.segments = segments;
  builder.front_u = front_u;
  builder.add_body(sections);

  // The handle: a flat-topped arch over the shoulder beside the neck, in the plane b = 0, its
  // legs sunk into the shoulder (the tube ends close inside the body).
  float arch_centre = -0.42f * half_a, arch_half = 0.36f * half_a;
  float leg_bottom = body_top + 0.25f * (shoulder_top - body_top), arch_top = 0.965f * height;
  Frame frame = builder.frame;
  auto arch = [=](float t) {
    float phi = pi * (1.0f - t);
    float c = std::cos(phi), s = std::sin(phi);
    // Superellipse (exponent 3): straight-ish legs and a flat grip.
    float a = arch_centre + arch_half * (c < 0 ? -1.0f : 1.0f) * std::pow(std::fabs(c), 2.0f / 3.0f);
    float y = leg_bottom + (arch_top - leg_bottom) * std::pow(std::fabs(s), 2.0f / 3.0f);
    return frame(a, 0.0f, y);
  };
  float perimeter = 4 * (half_a - corner) + 4 * (half_b - corner) + 2 * pi * corner;
  // Its uv: the front face's u under the grip, v at the top of the wall (paint, streaks start there).
  glm::vec2 u_range(front_u + (arch_centre - arch_half) / perimeter, front_u + (arch_centre + arch_half) / perimeter);
  float v_wall_top = 0.0f;
  for (const Vertex& vertex : builder.mesh.vertices)
    if (vertex.position.y <= body_top) v_wall_top = std::max(v_wall_top, vertex.uv.y);
  builder.add_tube(arch, frame.along_b, 0.08f * half_a, 0.11f * half_a, std::max(16, rings), 16, u_range,
                   glm::vec2(v_wall_top - 0.03f, v_wall_top));
  compute_tangents(builder.mesh);
  return builder.mesh;
}

}  // namespace

void add_bidon_meshes(MeshTable& table) {
  add_mesh_generator(table, "can",
      json{{"radius", 0.5}, {"depth", 0.3}, {"corner", 0.12}, {"height", 1.6}, {"front_u", 0.15}, {"segments", 128},
           {"rings", 64}},
      "Detergent jug standing on y = 0, `height` high: a rounded-rectangular body (half width `radius` along the "
      "front face, half depth `depth`, corner radius `corner`) with a filleted bottom, straight to 70% of the "
      "height, an elliptic shoulder up to an off-centre round neck (86%), a cap to the top, and a handle arching "
      "over the shoulder. u goes around the body proportional to arc length, u = front_u at the middle of the "
      "front face (outward normal at angle 2 pi front_u from +z toward +x), increasing toward +x there; v = mean "
      "arc length along the profile from the bottom centre (0) to the cap's top centre (1). The handle's u spans "
      "the front face's u under it and its v the top of the wall. segments around, rings along the profile.",
      make_can, 2);
}

}  // namespace shadelab::assets_detail
