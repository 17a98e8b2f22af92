// The glider's triangles against the template's shapes, written out again here.
#include <gtest/gtest.h>

#include <cmath>

#include "keyframe/gltf/glider_mesh.hpp"
#include "test_support.hpp"

namespace keyframe {
namespace {

// Scene units, at radius 1: rounding of the vertex positions only.
constexpr double kMeshTolerance = 1e-12;
// How far a step from a face's centre goes to find the inside or outside of the
// solid, at radius 1: below half the thinnest part (the tailplane, 0.03), above the
// most a 32-gon's side lies inside its circle (0.16 (1 - cos(pi / 32)) = 8e-4).
constexpr double kStep = 0.01;

// templates/default.inc's union, as inside-tests (radius 1).
bool in_cone(Vec3 p, double x0, double r0, double x1, double r1) {
  if (p.x < x0 || p.x > x1) return false;
  const double r = r0 + (r1 - r0) * (p.x - x0) / (x1 - x0);
  return std::hypot(p.y, p.z) <= r;
}
bool in_box(Vec3 p, Vec3 lo, Vec3 hi) {
  return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
}
bool in_template_glider(Vec3 p) {
  return in_cone(p, -0.80, 0.10, 0.50, 0.16) || length(p - Vec3{-0.80, 0, 0}) <= 0.10 ||
         in_cone(p, 0.50, 0.16, 0.95, 0.0) || in_box(p, {-0.20, -0.025, 0}, {0.20, 0.025, 0.85}) ||
         in_box(p, {-0.20, -0.025, -0.85}, {0.20, 0.025, 0}) ||
         in_box(p, {-0.80, 0, -0.02}, {-0.50, 0.34, 0.02}) ||
         in_box(p, {-0.80, 0.34, -0.02}, {-0.58, 0.45, 0.02}) ||
         in_box(p, {-0.80, -0.015, -0.30}, {-0.62, 0.015, 0.30});
}

TEST(GliderMesh, HasTheTemplatesColours) {
  const auto parts = glider_mesh(1);
  ASSERT_EQ(parts.size(), 5u);
  const struct {
    const char* name;
    Vec3 colour;
  } expected[] = {{"body", {0.95, 0.62, 0.12}},
                  {"red", {0.85, 0.08, 0.06}},
                  {"white", {0.92, 0.92, 0.9}},
                  {"green", {0.10, 0.70, 0.20}},
                  {"blue", {0.12, 0.30, 0.90}}};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    EXPECT_EQ(parts[i].name, expected[i].name);
    EXPECT_TRUE(test::near_vec(parts[i].colour, expected[i].colour, 0)) << parts[i].name;
  }
}

// Every face lies on the template's solid and faces out of it: a step from its centre
// against its normal goes in, a step along it leaves (but inside other shapes), and the
// vertex normals agree with the winding.
TEST(GliderMesh, FacesLieOnTheTemplatesShapesAndFaceOutwards) {
  std::size_t faces = 0, leaving = 0;
  for (const MeshPart& part : glider_mesh(1)) {
    ASSERT_EQ(part.positions.size(), part.normals.size());
    ASSERT_EQ(part.indices.size() % 3, 0u);
    ASSERT_FALSE(part.indices.empty()) << part.name;
    for (Vec3 n : part.normals) EXPECT_NEAR(length(n), 1, 1e-12);
    for (std::size_t i = 0; i < part.indices.size(); i += 3) {
      const std::uint32_t a = part.indices[i], b = part.indices[i + 1], c = part.indices[i + 2];
      ASSERT_LT(std::max({a, b, c}), part.positions.size());
      const Vec3 pa = part.positions[a], pb = part.positions[b], pc = part.positions[c];
      const Vec3 face = cross(pb - pa, pc - pa);
      ASSERT_GT(length(face), 0) << part.name << " triangle " << i / 3 << " has no area";
      EXPECT_GT(dot(face, part.normals[a] + part.normals[b] + part.normals[c]), 0)
          << part.name << " triangle " << i / 3 << ": its normals and its winding disagree";
      const Vec3 centre = (pa + pb + pc) * (1.0 / 3), out = normalized(face);
      EXPECT_TRUE(in_template_glider(centre - out * kStep))
          << part.name << " triangle " << i / 3 << " faces inwards";
      leaving += !in_template_glider(centre + out * kStep);
      ++faces;
    }
  }
  // Most faces are outside the other shapes too: not the front of the tail's sphere,
  // which lies inside the fuselage (measured: 721 of 1116 leave).
  EXPECT_GT(leaving, faces * 6 / 10);
}

// The template's extents at any radius: the nose at 0.95 r, the tail's sphere back to
// -0.9 r, the fin's tip at 0.45 r, the wing tips at 0.85 r either side.
TEST(GliderMesh, FitsTheObjectRadiusAtEveryScale) {
  for (double radius : {1e-4, 1.0, 3.5, 1e5}) {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    double farthest = 0;
    for (const MeshPart& part : glider_mesh(radius)) {
      for (Vec3 p : part.positions) {
        lo = component_min(lo, p);
        hi = component_max(hi, p);
        farthest = std::fmax(farthest, length(p));
      }
    }
    const double tolerance = kMeshTolerance * radius;
    EXPECT_NEAR(hi.x, 0.95 * radius, tolerance);
    EXPECT_NEAR(lo.x, -0.90 * radius, tolerance);
    EXPECT_NEAR(hi.y, 0.45 * radius, tolerance);
    EXPECT_NEAR(lo.y, -0.16 * radius, 0.01 * radius);  // the fuselage's polygon
    EXPECT_NEAR(hi.z, 0.85 * radius, tolerance);
    EXPECT_NEAR(lo.z, -0.85 * radius, tolerance);
    EXPECT_LE(farthest, radius);
  }
}

// Every vertex normal is near its triangle's own: smooth shading over the 32-gons and
// the sphere's rings turns it by 8 degrees at most (measured: 7.9 in the sphere, 5.3 in
// the nose cone), and a normal off the surface (a cone's slope the wrong way: 39
// degrees on the nose) shades the glider wrong in every viewer.
TEST(GliderMesh, VertexNormalsAreNearTheirFaces) {
  const double cos_limit = std::cos(10.0 * kPi / 180);
  for (const MeshPart& part : glider_mesh(1)) {
    for (std::size_t i = 0; i < part.indices.size(); i += 3) {
      const std::uint32_t a = part.indices[i], b = part.indices[i + 1], c = part.indices[i + 2];
      const Vec3 pa = part.positions[a], pb = part.positions[b], pc = part.positions[c];
      const Vec3 face = normalized(cross(pb - pa, pc - pa));
      for (std::uint32_t v : {a, b, c}) {
        EXPECT_GT(dot(face, part.normals[v]), cos_limit)
            << part.name << " triangle " << i / 3 << " vertex " << v;
      }
    }
  }
}

}  // namespace
}  // namespace keyframe
