// Whether a run may write its outputs where they are asked for: none over a file the
// run reads or writes itself, over a folder, or named as a frame.
#pragma once

#include <string>
#include <vector>

#include "keyframe/load/animation_options.hpp"
#include "keyframe/load/planned_animation.hpp"

namespace keyframe {

// Why a table (or another output of the run, the glTF asset) cannot be written to
// `path` ("-" always can), or "" when it can: `path` is a folder, names one of
// `others`, or names a frame of `prefix` (which the run writes, or removes as stale;
// no frame with an empty prefix).
std::string table_path_clash(const std::string& path, const std::string& prefix,
                             const std::vector<RunFile>& others);

// --poses, --keys and --gltf checked against each other and against every other file
// of the run (the inputs `plan` read, the template's copy at `template_copy_path`, the
// trail, the manifest): UsageError (load/run_error.hpp) naming the option on the first
// clash.
void check_output_paths(const AnimationOptions& options, const PlannedAnimation& plan,
                        const std::string& template_copy_path);

}  // namespace keyframe
