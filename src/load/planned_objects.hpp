// Load: INFILE's objects. A key file alone is one object; a scene file
// (input/scene_file.hpp) names several, each with its own key file, and its look.
#pragma once

#include <iosfwd>
#include <string>
#include <utility>

#include "keyframe/load/animation_options.hpp"
#include "keyframe/load/planned_animation.hpp"

namespace keyframe::internal {

// Reads INFILE and every file a scene file names (key files, `pov` includes, `mesh`
// models), each listed in plan.inputs, into plan.objects with their tracks; sets
// plan.source_name and plan.scene.named_objects. The clip runs from the earliest first
// key to the latest last: an object whose keys start later or end sooner holds its end
// pose there, which a scene file's line is warned of once. Every error of every file is
// reported (as --quiet and --werror ask) before it returns false.
bool load_objects(const AnimationOptions& options, PlannedAnimation& plan, std::ostream& messages);

// The clip: from the earliest first key of any object to the latest last key (the
// objects' tracks built).
std::pair<double, double> clip_span(const PlannedAnimation& plan);

// A template or `pov` include must declare KF_Object: without it every frame would fail
// in POV-Ray, one by one, long after this run.
bool declares_object(const std::string& text);

}  // namespace keyframe::internal
