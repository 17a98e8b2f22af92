// The default glider as triangles: templates/default.inc's union, shape by shape.
#include "keyframe/gltf/glider_mesh.hpp"

#include <cmath>
#include <utility>

namespace keyframe {

namespace {

// Around the fuselage: enough that its outline reads as round at any size a viewer
// shows it (a 32-gon is within 0.5 % of the circle's radius).
constexpr int kSegments = 32;
// From pole to pole of the tail's sphere.
constexpr int kRings = 16;

std::uint32_t add_vertex(MeshPart& part, Vec3 position, Vec3 normal) {
  part.positions.push_back(position);
  part.normals.push_back(normalized(normal));
  return static_cast<std::uint32_t>(part.positions.size() - 1);
}

// Wound so that the face's normal points the way its vertices' normals do: each shape
// is convex, so its vertex normals say which side is out.
void add_triangle(MeshPart& part, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const auto& p = part.positions;
  const auto& n = part.normals;
  const Vec3 face = cross(p[b] - p[a], p[c] - p[a]);
  if (dot(face, n[a] + n[b] + n[c]) < 0) std::swap(b, c);
  part.indices.insert(part.indices.end(), {a, b, c});
}

Vec3 around_x(double x, double r, double phi) { return {x, r * std::cos(phi), r * std::sin(phi)}; }

// A cone's side about the x axis from (x0, r0) to (x1, r1), without its ends: each end
// of the template's cones lies inside the next shape. A radius of 0 is an apex, with
// a vertex of its own for each segment so that the normals there stay the side's.
void add_cone(MeshPart& part, double x0, double r0, double x1, double r1) {
  const double slope = (r0 - r1) / (x1 - x0);  // the normal's x for a unit radial part
  const auto normal = [&](double phi) { return Vec3{slope, std::cos(phi), std::sin(phi)}; };
  for (int j = 0; j < kSegments; ++j) {
    const double a = 2 * kPi * j / kSegments, b = 2 * kPi * (j + 1) / kSegments;
    const double mid = (a + b) / 2;
    if (r1 == 0) {
      const std::uint32_t p = add_vertex(part, around_x(x0, r0, a), normal(a));
      const std::uint32_t q = add_vertex(part, around_x(x0, r0, b), normal(b));
      const std::uint32_t apex = add_vertex(part, {x1, 0, 0}, normal(mid));
      add_triangle(part, p, q, apex);
      continue;
    }
    const std::uint32_t p = add_vertex(part, around_x(x0, r0, a), normal(a));
    const std::uint32_t q = add_vertex(part, around_x(x0, r0, b), normal(b));
    const std::uint32_t s = add_vertex(part, around_x(x1, r1, b), normal(b));
    const std::uint32_t t = add_vertex(part, around_x(x1, r1, a), normal(a));
    add_triangle(part, p, q, s);
    add_triangle(part, p, s, t);
  }
}

// A sphere with its poles on the x axis, fans at the poles (no triangle of zero area).
void add_sphere(MeshPart& part, Vec3 centre, double radius) {
  const auto point = [&](int ring, double phi) {
    const double theta = kPi * ring / kRings;
    return Vec3{std::cos(theta), std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi)};
  };
  for (int ring = 0; ring < kRings; ++ring) {
    for (int j = 0; j < kSegments; ++j) {
      const double a = 2 * kPi * j / kSegments, b = 2 * kPi * (j + 1) / kSegments;
      const Vec3 p0 = point(ring, a), p1 = point(ring, b);
      const Vec3 p2 = point(ring + 1, b), p3 = point(ring + 1, a);
      const auto vertex = [&](Vec3 unit) { return add_vertex(part, centre + unit * radius, unit); };
      if (ring == 0) {
        add_triangle(part, vertex(p0), vertex(p2), vertex(p3));
      } else if (ring == kRings - 1) {
        add_triangle(part, vertex(p0), vertex(p1), vertex(p2));
      } else {
        const std::uint32_t i0 = vertex(p0), i1 = vertex(p1), i2 = vertex(p2), i3 = vertex(p3);
        add_triangle(part, i0, i1, i2);
        add_triangle(part, i0, i2, i3);
      }
    }
  }
}

double component(Vec3 v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

// An axis-aligned box: six faces of four vertices each, flat normals.
void add_box(MeshPart& part, Vec3 lo, Vec3 hi) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      // The corner of the face on `side` of `axis` at (u, v) along the other two axes.
      const auto corner = [&](int u, int v) {
        double c[3];
        c[axis] = component(side ? hi : lo, axis);
        c[(axis + 1) % 3] = component(u ? hi : lo, (axis + 1) % 3);
        c[(axis + 2) % 3] = component(v ? hi : lo, (axis + 2) % 3);
        return Vec3{c[0], c[1], c[2]};
      };
      double n[3] = {0, 0, 0};
      n[axis] = side ? 1 : -1;
      const Vec3 normal{n[0], n[1], n[2]};
      const std::uint32_t a = add_vertex(part, corner(0, 0), normal);
      const std::uint32_t b = add_vertex(part, corner(1, 0), normal);
      const std::uint32_t c = add_vertex(part, corner(1, 1), normal);
      const std::uint32_t d = add_vertex(part, corner(0, 1), normal);
      add_triangle(part, a, b, c);
      add_triangle(part, a, c, d);
    }
  }
}

}  // namespace

std::vector<MeshPart> glider_mesh(double radius) {
  // The template's colours; glTF's roughness stands in for its specular highlights
  // (`specular 0.4 roughness 0.02`, a small bright one; `specular 0.3`, a softer one).
  MeshPart body{"body", {0.95, 0.62, 0.12}, 0.35, {}, {}, {}};
  MeshPart red{"red", {0.85, 0.08, 0.06}, 0.35, {}, {}, {}};
  MeshPart white{"white", {0.92, 0.92, 0.9}, 0.45, {}, {}, {}};
  MeshPart green{"green", {0.10, 0.70, 0.20}, 0.45, {}, {}, {}};
  MeshPart blue{"blue", {0.12, 0.30, 0.90}, 0.45, {}, {}, {}};

  // fuselage, tapering towards the tail, and the nose cone
  add_cone(body, -0.80, 0.10, 0.50, 0.16);
  add_sphere(body, {-0.80, 0, 0}, 0.10);
  add_cone(red, 0.50, 0.16, 0.95, 0.0);
  // wings: +z green, -z blue
  add_box(green, {-0.20, -0.025, 0}, {0.20, 0.025, 0.85});
  add_box(blue, {-0.20, -0.025, -0.85}, {0.20, 0.025, 0});
  // tail fin, up (+y), with a red tip
  add_box(white, {-0.80, 0, -0.02}, {-0.50, 0.34, 0.02});
  add_box(red, {-0.80, 0.34, -0.02}, {-0.58, 0.45, 0.02});
  // tailplane
  add_box(white, {-0.80, -0.015, -0.30}, {-0.62, 0.015, 0.30});

  std::vector<MeshPart> parts{body, red, white, green, blue};
  for (MeshPart& part : parts) {
    for (Vec3& p : part.positions) p = p * radius;
  }
  return parts;
}

MeshPart sphere_part(std::string name, Vec3 colour, double roughness, double radius) {
  MeshPart part{std::move(name), colour, roughness, {}, {}, {}};
  add_sphere(part, {0, 0, 0}, radius);
  return part;
}

}  // namespace keyframe
