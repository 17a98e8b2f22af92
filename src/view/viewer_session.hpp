// Loading for the viewer: the animation from the options, as the batch run loads it
// (the same messages, the same exit statuses), plus each object's triangles; used at the
// start and on every reload.
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "keyframe/load/animation_options.hpp"
#include "keyframe/view/viewed_animation.hpp"

namespace keyframe::view {

struct Loaded {
  std::unique_ptr<ViewedAnimation> animation;  // nothing after errors
  int status = 0;                              // the exit status those errors give
};

// Messages (errors, warnings) go to `messages` as the batch run writes them.
Loaded load_viewed(const AnimationOptions& options, std::ostream& messages);

// The time --at or --at-frame asks for (the start without them); a message and
// nothing when it is outside the animation.
std::optional<double> requested_time(const AnimationOptions& options,
                                     const ViewedAnimation& animation, std::ostream& messages);

// "anim.key: 12 keys, 4 s", for the reload line and the window's title; a scene file's
// "scene.txt: 3 objects, 30 keys, 4 s" counts every object's keys together.
std::string describe(const ViewedAnimation& animation);

}  // namespace keyframe::view
