// The default template's glider (templates/default.inc) as triangles, for exports
// that cannot run POV-Ray's CSG (glTF). Same shapes, sizes and colours: the fuselage
// cone and its rounded tail, the red nose, the green (+z) and blue (-z) wings, the
// white fin with its red tip and the tailplane, scaled by the object radius.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "keyframe/base/math.hpp"

namespace keyframe {

// Triangles of one colour. In POV-Ray's axes, like the template: every triangle
// (a, b, c) has cross(b - a, c - a) pointing out of the solid, and each vertex
// carries its unit outward normal.
struct MeshPart {
  std::string name;  // "body", "red", ...
  Vec3 colour;       // linear RGB, as the template's rgb (assumed_gamma 1.0)
  double roughness;  // PBR roughness standing in for the template's finish
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<std::uint32_t> indices;  // three a triangle
};

// The glider at `radius` (KF_Object_Radius): the nose at 0.95 radius, the wing tips
// 0.87 radius from the origin, as in the template.
std::vector<MeshPart> glider_mesh(double radius);

// A sphere of `radius` about the origin, as the glider's tail is made (a 32-gon around,
// 16 rings from pole to pole): the viewer's stand-in for an object it cannot draw.
MeshPart sphere_part(std::string name, Vec3 colour, double roughness, double radius);

}  // namespace keyframe
