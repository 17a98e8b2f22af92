// How large a sphere looks through a perspective camera, and the lens or distance
// that gives it a chosen size.
//
// A sphere of radius r whose centre lies on the view axis at distance d > r is seen
// as a disc: its silhouette is the cone of half angle asin(r / d) about the axis,
// which meets an image plane at focal distance f in a circle of radius
// f tan(asin(r / d)) = f r / sqrt(d^2 - r^2). The image is 2 f tan(v / 2) high for
// a vertical field of view v, so the disc fills
//
//     F = r / (sqrt(d^2 - r^2) tan(v / 2))
//
// of the image height: exactly, not the small-angle r / (d tan(v / 2)), which is
// 1 % too small at F = 0.4 through the 40-degree lens, 5 % at F = 0.9, and more
// through a wider lens or close up.
// POV-Ray's `angle` is the horizontal field of view h; with `right x * W/H` and
// `up y`, tan(h / 2) = (W / H) tan(v / 2).
#pragma once

namespace keyframe {

// The field of view the default lens has, and the one `fixed` always uses (degrees,
// vertical).
constexpr double kNominalVerticalFovDegrees = 40;

// The fraction of the image height filled by a sphere of `radius` on the view axis
// at `distance` (> radius), for the vertical field of view `vertical_fov` (radians).
double sphere_height_fraction(double radius, double distance, double vertical_fov);

// The vertical field of view (radians) at which that sphere fills `fraction` of the
// image height: 2 atan(r / (F sqrt(d^2 - r^2))). distance > radius.
double vertical_fov_for_framing(double radius, double distance, double fraction);

// The distance at which the sphere fills `fraction` of the image height through a
// lens of vertical field of view `vertical_fov` (radians): r sqrt(1 + 1 / (F tan(v/2))^2).
double distance_for_framing(double radius, double vertical_fov, double fraction);

// POV-Ray's horizontal `angle` from the vertical field of view, for width / height
// = aspect, and back (radians).
double horizontal_fov(double vertical_fov, double aspect);
double vertical_fov(double horizontal_fov, double aspect);

// --framing F is the share of the image height, or of the width where the image is
// narrower than it is high, so that the sphere always fits: the share of the height
// is then F * W / H.
double height_fraction(double framing, double aspect);

}  // namespace keyframe
