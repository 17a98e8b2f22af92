// Load: text to a planned animation. The order of the checks is the order of the
// messages a user sees: the --ease spec, the keyframes, the template, the frame count,
// the camera path, the --gltf-mesh model, the camera plan.
#include "keyframe/load/planned_animation.hpp"

#include <filesystem>
#include <ostream>
#include <string>
#include <utility>

#include "keyframe/base/input_file.hpp"
#include "keyframe/base/number_format.hpp"
#include "keyframe/base/report.hpp"
#include "keyframe/input/camera_keys.hpp"
#include "keyframe/input/ease_spec.hpp"
#include "keyframe/input/ease_table.hpp"
#include "keyframe/input/gltf_mesh.hpp"
#include "keyframe/input/raw_keyframes.hpp"
#include "keyframe/input/scene_file.hpp"
#include "keyframe/motion/easing.hpp"
#include "planned_objects.hpp"

namespace keyframe {

namespace {

// An input file read by `read` (read_input, read_gltf_mesh), noted first in the plan's
// list of inputs as `what`; RunError, `option` before the reader's message, when it
// cannot be read.
template <class Read>
auto read_listed(const std::string& path, const char* what, const std::string& option,
                 PlannedAnimation& plan, Read read) {
  plan.inputs.push_back({path, what});
  try {
    return read(path);
  } catch (const std::runtime_error& e) {
    throw RunError(option + e.what());
  }
}

// --ease SPEC: a CSS timing, or table:FILE, read and checked like the keyframes.
std::optional<Ease> resolve_ease(const std::string& spec, PlannedAnimation& plan,
                                 std::ostream& messages) {
  if (const std::optional<std::string> path = ease_table_path(spec)) {
    const std::string text =
        read_listed(*path, "the --ease table", "--ease table: ", plan, read_input);
    Diagnostics diagnostics(*path);
    std::optional<EaseTable> table = parse_ease_table(text, diagnostics);
    for (const Diagnostic& d : diagnostics.items()) messages << diagnostics.format(d) << '\n';
    if (!table) return std::nullopt;
    return make_ease(std::move(*table));
  }
  std::string error;
  const std::optional<EaseSpec> ease = parse_ease_spec(spec, error);
  if (!ease) throw UsageError("--ease: " + error);
  return make_ease(*ease);
}

std::string read_template(const std::string& path, PlannedAnimation& plan) {
  std::string text = read_listed(path, "the template", "template: ", plan, read_input);
  if (!internal::declares_object(text)) {
    throw RunError("template '" + path +
                   "' declares no KF_Object (expected '#declare KF_Object = ...')");
  }
  return text;
}

// The template's scenery block, which the viewer draws with, checked in every run: a
// block the viewer cannot read is an error in the batch run too, so that the window
// and the frames never disagree about one template. False after reporting its errors.
bool load_scenery(const AnimationOptions& options, PlannedAnimation& plan, std::ostream& messages) {
  Diagnostics diagnostics(options.template_path);
  const std::optional<Scenery> scenery = read_scenery(plan.template_text, diagnostics);
  if (scenery) plan.scenery = *scenery;
  return !report(diagnostics, {options.quiet, options.werror}, messages) && scenery;
}

// --camera path:FILE: read, parsed and checked like the keyframes, and against the
// object's path (no key inside the object). False after reporting its errors.
bool load_camera_path(const AnimationOptions& options, PlannedAnimation& plan,
                      std::ostream& messages) {
  const std::string text =
      read_listed(options.camera_path, "the camera path file", "--camera path: ", plan, read_input);
  Diagnostics diagnostics(options.camera_path);
  const RawKeyframes raw = parse_camera_keys(text, diagnostics);
  // Validating what failed to parse would only add confusing follow-on errors.
  if (!diagnostics.has_errors()) {
    std::optional<CameraPath> path =
        build_camera_path(raw, options.interpolation.translation, diagnostics);
    if (path) plan.keyed_camera.emplace(std::move(*path));
  }
  if (plan.keyed_camera) {
    check_camera_keys_clear(raw, *plan.keyed_camera, *plan.target, diagnostics);
  }
  return !report(diagnostics, {options.quiet, options.werror}, messages) && plan.keyed_camera;
}

// From the earliest first key of any object to the latest last key.
FrameTiming checked_timing(const AnimationOptions& options, const PlannedAnimation& plan) {
  const auto [start, end] = internal::clip_span(plan);
  const auto timing = frame_timing(start, end, options.fps, options.max_frames);
  if (!timing) {
    throw RunError("the animation would have " +
                   format_number(unlimited_frame_count(start, end, options.fps)) + " frames (" +
                   format_number(end - start) + " s at " + format_number(options.fps) +
                   " fps), more than the limit of " + std::to_string(options.max_frames) +
                   "; raise it with --max-frames if that is meant");
  }
  return *timing;
}

// The camera's target: every object, each with its weight, or with --camera chase:NAME
// or track:NAME the one named alone (the others weigh nothing).
CameraTarget camera_target(const AnimationOptions& options, const PlannedAnimation& plan) {
  const std::string& alone = options.camera_object;
  std::vector<TargetMember> members;
  std::string names;
  for (const PlannedObject& object : plan.objects) {
    const bool framed = alone.empty() ? object.weight > 0 : object.name == alone;
    members.push_back({object.name, &*object.interpolator, object.radius,
                       framed ? (alone.empty() ? object.weight : 1.0) : 0.0});
    names += (names.empty() ? "" : ", ") + object.name;
  }
  if (!alone.empty() && !plan.scene.named_objects) {
    throw UsageError("--camera " +
                     std::string(options.camera.mode == CameraMode::chase ? "chase" : "track") +
                     ":" + alone + " names an object of a scene file, and " + plan.source_name +
                     " is a key file: its one object is filmed with --camera " +
                     (options.camera.mode == CameraMode::chase ? "chase" : "track"));
  }
  if (!alone.empty() && std::none_of(members.begin(), members.end(),
                                     [](const TargetMember& m) { return m.weight > 0; })) {
    throw UsageError("--camera: " + plan.source_name + " has no object named '" + alone +
                     "' (its objects: " + names + ")");
  }
  if (members.size() == 1)
    return CameraTarget::single(*plan.objects.front().interpolator, plan.objects.front().radius);
  return CameraTarget(std::move(members));
}

// The box of every object's path, weighed or not, for the scenery.
PathBounds scene_bounds(const PlannedAnimation& plan) {
  if (plan.objects.size() == 1) return sample_path_bounds(*plan.target, plan.timing);
  std::vector<TargetMember> all;
  for (const PlannedObject& object : plan.objects) {
    all.push_back({object.name, &*object.interpolator, object.radius, 1.0});
  }
  return sample_path_bounds(CameraTarget(std::move(all)), plan.timing);
}

// The scenery's bounds over every object; the camera's over the framed ones.
void plan_camera(const AnimationOptions& options, PlannedAnimation& plan) {
  SceneSettings& scene = plan.scene;
  scene.path = scene_bounds(plan);
  scene.object_radius = plan.objects.front().radius;
  for (const PlannedObject& object : plan.objects) {
    scene.object_radius = std::max(scene.object_radius, object.radius);
  }
  const PathBounds framed =
      plan.objects.size() == 1 ? scene.path : sample_path_bounds(*plan.target, plan.timing);
  try {
    plan.camera.emplace(*plan.target, plan.timing, options.camera, framed,
                        plan.keyed_camera ? &*plan.keyed_camera : nullptr, options.blur);
  } catch (const CameraError& e) {
    if (options.camera.mode != CameraMode::path) throw RunError(e.what());
    throw RunError("--camera path:" + options.camera_path + ": " + e.what());
  }
  scene.camera_min = plan.camera->location_min();
  scene.camera_max = plan.camera->location_max();
}

// Members so far apart that one is under 2 % of the image height are all kept in frame
// (camera.hpp); one warning, at the line of the first that is, names each and when.
// False when --werror makes it an error.
bool warn_about_small_members(const AnimationOptions& options, const PlannedAnimation& plan,
                              std::ostream& messages) {
  const std::vector<SmallMember>& small = plan.camera->small_members();
  if (small.empty()) return true;
  std::string which;
  for (const SmallMember& member : small) {
    which += (which.empty() ? "" : ", ") + member.name + " (" + format_number(member.first_time) +
             " to " + format_number(member.last_time) + " s, down to " +
             format_number(100 * member.smallest_fraction) + " %)";
  }
  SourcePosition where;
  for (const PlannedObject& object : plan.objects) {
    if (object.name == small.front().name) where = object.where;
  }
  Diagnostics diagnostics(plan.source_name);
  diagnostics.warning(where, "the objects are so far apart that " +
                                 std::string(small.size() == 1 ? "this one is" : "these are") +
                                 " under " + format_number(100 * kSmallMemberFraction) +
                                 " % of the image height: " + which +
                                 "; every object is kept in frame (a lower weight, weight 0, or "
                                 "--camera chase:NAME frames the others closer)");
  return !report(diagnostics, {options.quiet, options.werror}, messages);
}

}  // namespace

PlannedObject::PlannedObject() = default;
PlannedObject::~PlannedObject() = default;
PlannedAnimation::PlannedAnimation() = default;
PlannedAnimation::~PlannedAnimation() = default;

std::string include_file_name(const std::string& path, const char* what) {
  const std::string name = std::filesystem::path(path).filename().string();
  // It is written inside a POV-Ray string literal, which has no escape for these.
  if (name.find_first_of("\"\\") != std::string::npos) {
    throw RunError(std::string(what) + " file name '" + name + "' must not contain '\"' or '\\'");
  }
  return name;
}

std::unique_ptr<const PlannedAnimation> load_animation(const AnimationOptions& options,
                                                       std::ostream& messages) {
  auto plan = std::make_unique<PlannedAnimation>();
  InterpolationOptions interpolation = options.interpolation;
  const std::optional<Ease> ease = resolve_ease(options.ease_spec, *plan, messages);
  if (!ease) return nullptr;
  interpolation.ease = *ease;
  if (!internal::load_objects(options, *plan, messages)) return nullptr;

  plan->template_text = read_template(options.template_path, *plan);
  if (!load_scenery(options, *plan, messages)) return nullptr;
  plan->scene.template_include = include_file_name(options.template_path, "template");
  plan->timing = checked_timing(options, *plan);
  for (PlannedObject& object : plan->objects) {
    InterpolationOptions own = interpolation;
    own.translation = object.translation.value_or(own.translation);
    own.rotation = object.rotation.value_or(own.rotation);
    object.interpolator.emplace(*object.track, own);
  }
  plan->target.emplace(camera_target(options, *plan));
  if (options.camera.mode == CameraMode::path && !load_camera_path(options, *plan, messages)) {
    return nullptr;
  }
  if (!options.gltf_mesh_path.empty()) {
    std::shared_ptr<const GltfMesh> mesh = std::make_shared<const GltfMesh>(read_listed(
        options.gltf_mesh_path, "the --gltf-mesh model", "--gltf-mesh: ", *plan, read_gltf_mesh));
    for (PlannedObject& object : plan->objects) {
      if (!object.mesh) object.mesh = mesh;
    }
  }

  SceneSettings& scene = plan->scene;
  scene.aspect = options.camera.aspect();
  scene.frame_count = plan->timing.count;
  scene.blur = options.blur;
  plan_camera(options, *plan);
  if (!warn_about_small_members(options, *plan, messages)) return nullptr;
  return plan;
}

}  // namespace keyframe
