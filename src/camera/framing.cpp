// Lens arithmetic for the camera stage (framing.hpp has the derivation).
#include "keyframe/camera/framing.hpp"

#include <algorithm>
#include <cmath>

namespace keyframe {

namespace {
// sqrt(d^2 - r^2) as sqrt((d - r)(d + r)): no cancellation when d is close to r.
double tangent_length(double radius, double distance) {
  return std::sqrt((distance - radius) * (distance + radius));
}
}  // namespace

double sphere_height_fraction(double radius, double distance, double vertical_fov) {
  return radius / (tangent_length(radius, distance) * std::tan(vertical_fov / 2));
}

double vertical_fov_for_framing(double radius, double distance, double fraction) {
  return 2 * std::atan(radius / (fraction * tangent_length(radius, distance)));
}

double distance_for_framing(double radius, double vertical_fov, double fraction) {
  const double k = 1 / (fraction * std::tan(vertical_fov / 2));
  return radius * std::sqrt(1 + k * k);
}

double horizontal_fov(double vertical_fov, double aspect) {
  return 2 * std::atan(aspect * std::tan(vertical_fov / 2));
}

double vertical_fov(double horizontal_fov, double aspect) {
  return 2 * std::atan(std::tan(horizontal_fov / 2) / aspect);
}

double height_fraction(double framing, double aspect) { return framing * std::min(1.0, aspect); }

}  // namespace keyframe
