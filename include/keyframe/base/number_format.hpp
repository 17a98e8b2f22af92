// The one way a number is written into a scene (and quoted beside scene values in
// messages). Every stage that writes numbers includes this, so it sits below them all.
#pragma once

#include <string>

#include "keyframe/base/math.hpp"

namespace keyframe {

// Digits after the decimal point of every number written to a scene. Matrix entries
// are in [-1, 1], so this keeps them within 5e-11 of the computed value.
constexpr int kSceneDecimals = 10;

// Fixed-point with kSceneDecimals decimals, trailing zeros dropped ("0.5", "2",
// "-0.125"), -0 written as 0. A value that is not finite is a bug upstream: it throws
// std::logic_error rather than write a scene POV-Ray would misread.
void append_number(std::string& out, double value);
std::string format_number(double value);
// A POV-Ray vector of three such numbers: "<x, y, z>"; of two (a UV vector): "<x, y>".
void append_vector(std::string& out, Vec3 v);
void append_vector2(std::string& out, double x, double y);

}  // namespace keyframe
