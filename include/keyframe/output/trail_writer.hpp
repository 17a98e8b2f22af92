// The trail (--trail): each object's path sampled over the whole clip, and its keys,
// written once beside the frames as a POV-Ray include that every frame includes
// before the template. The template decides how (and whether) to draw it.
//
// It sits beside the scene writer: it needs the sampler and the number format,
// nothing above them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "keyframe/load/planned_animation.hpp"
#include "keyframe/motion/interpolate.hpp"
#include "keyframe/motion/sampler.hpp"

namespace keyframe {

// Every frame parses the include: a million-frame run must not make each of them read
// a million points. 4096 points keep a path smooth on any screen (a point every few
// pixels along a path that crosses a 4K image three times).
constexpr std::size_t kTrailMaxPoints = 4096;

// The times the trail is sampled at, increasing: every frame's time and every one of
// `key_times` (key_passing_times(): when the object is at a key), so a linear path's
// corners are exact. When there would be more than
// `max_points`, evenly spaced times from the first frame to the last take the frames'
// place (still every key time): then there are at most max(max_points, key times + 2).
// Times closer than a billionth of a frame are one time (a key's, when one is among
// them): a frame time that is a key's up to rounding gives no second, zero-length step.
std::vector<double> trail_times(const std::vector<double>& key_times, const FrameTiming& timing,
                                std::size_t max_points = kTrailMaxPoints);

// The include's whole text: KF_Trail_Count, KF_Trail_Points (positions at the times
// above, from the sampler, so exactly where the frames put the object),
// KF_Trail_Times, KF_Trail_Key_Count, KF_Trail_Keys and KF_Trail_Key_Times.
std::string trail_include(const Interpolator& interpolator, const FrameTiming& timing,
                          std::size_t max_points = kTrailMaxPoints);

// A scene file's include: KF_Trails (how many objects), and one entry an object, in
// the scene file's order: KF_Trails_Name (its NAME, a string), KF_Trails_Position (the
// identifier KF_<NAME>_Position, which each frame declares before it includes the
// trail, so that the template need not know the names), and KF_Trails_Points,
// KF_Trails_Times, KF_Trails_Keys and KF_Trails_Key_Times (each an array, as the one
// object's above). The counts are the arrays' dimension_size(). The objects share
// `max_points`: each is sampled as trail_times() does with max_points / objects
// (at least 2), so that a frame parses no more points for many objects than for one.
std::string scene_trail_include(const std::deque<PlannedObject>& objects, const FrameTiming& timing,
                                std::size_t max_points = kTrailMaxPoints);

// The plan's: a key file's trail_include() of its one object, a scene file's
// scene_trail_include() (plan.scene.named_objects).
std::string trail_include(const PlannedAnimation& plan, std::size_t max_points = kTrailMaxPoints);

// Its file name beside the frames: PREFIX + "trail.inc" ("out/f_" -> "out/f_trail.inc").
// Not a frame name (no digits after the prefix), so removing stale frames spares it.
std::string trail_path(std::string_view prefix);

// Writes the plan's trail_include() to trail_path(prefix) as write_file_if_changed()
// does (whole or not at all, and an unchanged trail keeps its mtime, so no frame is
// rendered again for it). Throws std::runtime_error naming the path.
void write_trail(const std::string& prefix, const PlannedAnimation& plan);

// A run without --trail removes the trail an earlier run with the same prefix left:
// keyframe owns that name, and an include no frame uses would be only misleading
// (render-plan would take it for a template). Throws std::runtime_error.
void remove_stale_trail(const std::string& prefix);

}  // namespace keyframe
