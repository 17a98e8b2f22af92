// Loading and reloading the viewer's animation.
#include "viewer_session.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

#include "keyframe/base/number_format.hpp"
#include "keyframe/gltf/gltf_mesh_parts.hpp"
#include "keyframe/load/planned_animation.hpp"
#include "keyframe/load/run_error.hpp"

namespace keyframe::view {

namespace {

// The bounding sphere's colour: the viewer's own (no template draws one), a violet
// that neither the glider, the ground, the sky nor the trail has (its key marks are a
// redder magenta), so it reads as a stand-in.
constexpr Vec3 kBoundingSphereColour{0.6, 0.04, 1.0};

ObjectShape object_shape(const PlannedObject& object) {
  ObjectShape shape;
  if (object.mesh) {
    shape.mesh = gltf_mesh_parts(*object.mesh);
  } else if (!object.pov_include.empty()) {
    shape.mesh = {sphere_part("bounding sphere", kBoundingSphereColour, 0.6, object.radius)};
    shape.bounding_sphere = true;
  } else {
    shape.mesh = glider_mesh(object.radius);
  }
  return shape;
}

}  // namespace

Loaded load_viewed(const AnimationOptions& options, std::ostream& messages) {
  Loaded loaded;
  try {
    std::unique_ptr<const PlannedAnimation> plan = load_animation(options, messages);
    if (!plan) {
      loaded.status = kExitInputError;
      return loaded;
    }
    std::vector<ObjectShape> shapes;
    for (const PlannedObject& object : plan->objects) shapes.push_back(object_shape(object));
    loaded.animation = std::make_unique<ViewedAnimation>(std::move(plan), std::move(shapes));
  } catch (...) {
    // As the batch run reports it; a reload that meets one keeps the last animation.
    loaded.status = report_error(messages);
  }
  return loaded;
}

std::optional<double> requested_time(const AnimationOptions& options,
                                     const ViewedAnimation& animation, std::ostream& messages) {
  const FrameTiming& timing = animation.timing();
  if (options.at_frame) {
    if (*options.at_frame >= timing.count) {
      messages << "keyframe: error: --at-frame " << *options.at_frame << ": the animation has "
               << timing.count << (timing.count == 1 ? " frame" : " frames") << " (0 to "
               << timing.count - 1 << ")\n";
      return std::nullopt;
    }
    return timing.time(*options.at_frame);
  }
  if (options.at_time) {
    const double t = *options.at_time;
    if (!std::isfinite(t)) {
      messages << "keyframe: error: --at: expected a time in seconds\n";
      return std::nullopt;
    }
    if (!(t >= animation.start() - 1e-9 && t <= animation.end() + 1e-9)) {
      messages << "keyframe: error: --at " << format_number(t) << ": outside the animation, "
               << format_number(animation.start()) << " s to " << format_number(animation.end())
               << " s\n";
      return std::nullopt;
    }
    return std::clamp(t, animation.start(), animation.end());
  }
  return animation.start();
}

std::string describe(const ViewedAnimation& animation) {
  std::ostringstream out;
  const std::size_t keys = animation.key_count();
  out << animation.plan().source_name << ": ";
  if (animation.plan().scene.named_objects) {
    out << animation.object_count() << (animation.object_count() == 1 ? " object, " : " objects, ");
  }
  out << keys << (keys == 1 ? " key, " : " keys, ")
      << format_number(animation.end() - animation.start()) << " s";
  return out.str();
}

}  // namespace keyframe::view
