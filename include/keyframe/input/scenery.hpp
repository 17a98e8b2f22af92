// The scenery's numbers: the block of `#declare`s between a template's two marker lines
// (templates/default.inc, docs/viewer.md), which POV-Ray reads as it is and the viewer
// reads too, so that the window draws the ground, sky, fog, lights and trail the
// template's frames show.
//
// The block's syntax is a small part of POV-Ray's: between a line
// `// keyframe-scenery: begin` and a line `// keyframe-scenery: end`, every line is
// blank, a `//` comment, or `#declare KF_Name = number;` or
// `#declare KF_Name = <x, y, z>;` (a `//` comment may follow). A name the viewer does
// not draw with is allowed and left to the template; a vector name given a number
// means that number three times, as POV-Ray promotes it (`rgb 0.35`).
#pragma once

#include <optional>
#include <string_view>

#include "keyframe/base/diagnostics.hpp"
#include "keyframe/base/math.hpp"

namespace keyframe {

// The names and meanings are the block's comments' in templates/default.inc.
struct Scenery {
  Vec3 ground_light, ground_dark;
  double ground_diffuse = 0, ground_ambient = 0;
  double ground_below_path = 0, ground_below_camera = 0;
  double square_steps = 0, square_growth = 0, square_distance = 0, square_reach = 0,
         square_blend = 0;
  Vec3 sky_horizon, sky_band, sky_zenith;
  double sky_band_at = 0;
  Vec3 fog_colour;
  double fog_distance = 0;
  Vec3 sun_direction, sun_colour, fill_direction, fill_colour;
  double sun_brightness = 0;
  Vec3 trail_travelled_colour, trail_ahead_colour, trail_key_colour;
};

// The default template's block, read from templates/default.inc when keyframe was built.
const Scenery& default_scenery();

// The block of `template_text` over the defaults: a name it declares replaces the
// default's value, and a template without the block is the defaults. Nothing, after
// reporting its errors to `diagnostics` (a line of another form, an end without a
// begin or a begin without an end, a name declared twice, a vector where a number
// belongs).
std::optional<Scenery> read_scenery(std::string_view template_text, Diagnostics& diagnostics);

}  // namespace keyframe
