// Load: from the input files and the options to a planned animation, written nowhere:
// the keys read and checked (input/), the curves through them and the frames' times
// (motion/), the camera planned over every frame and sub-frame (camera/), and what
// every scene shares. The writers (output/, gltf/) and any other consumer start here.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "keyframe/camera/camera.hpp"
#include "keyframe/camera/camera_path.hpp"
#include "keyframe/input/scenery.hpp"
#include "keyframe/input/track.hpp"
#include "keyframe/load/animation_options.hpp"
#include "keyframe/load/run_error.hpp"
#include "keyframe/motion/interpolate.hpp"
#include "keyframe/motion/motion_blur.hpp"
#include "keyframe/motion/sampler.hpp"

namespace keyframe {

struct GltfMesh;  // input/gltf_mesh.hpp, which speaks tinygltf

// A file of the run as the options name it, and what it is, for messages ("the
// keyframe file", "the template", ...).
struct RunFile {
  std::string path;  // "-": standard input or output
  std::string what;
};

// What stays the same in every frame of an animation.
struct SceneSettings {
  std::string template_include;  // as written in #include "...", relative to the frame
  // --trail: the trail include (trail_writer.hpp), included just before the template
  // so the template can draw it; empty without --trail, and the frame is as before.
  std::string trail_include;
  double aspect = 4.0 / 3.0;  // width / height: POV-Ray's `right`
  double object_radius = 1;
  PathBounds path;
  Vec3 camera_min, camera_max;  // the box of the camera's locations over the clip
  std::uint64_t frame_count = 1;
  // --motion-blur and --shutter (motion_blur.hpp). With sub-frames, each frame's own
  // scene says so in a comment (so that it changes, and its image is rendered again,
  // whenever the blur does); without, frames are as they always were.
  MotionBlur blur;
};

// Everything a run knows before it writes. It refers to itself (the interpolator to
// the track, the camera to both), so it stays where load_animation() made it.
struct PlannedAnimation {
  PlannedAnimation();
  ~PlannedAnimation();  // where GltfMesh is whole
  PlannedAnimation(const PlannedAnimation&) = delete;
  PlannedAnimation& operator=(const PlannedAnimation&) = delete;

  // Every file read, in the order it was read, its path as the options give it: the
  // --ease table, the keyframes, the template, the --camera path, the --gltf-mesh model.
  // An output must not overwrite one (run/output_paths.hpp); the viewer reloads when
  // one changes.
  std::vector<RunFile> inputs;
  std::string source_name;  // the keyframe file as messages name it ("<stdin>")
  std::optional<Track> track;
  std::optional<Interpolator> interpolator;  // over *track
  std::optional<CameraTarget> target;        // what the camera films: *interpolator
  FrameTiming timing;
  std::optional<CameraPath> keyed_camera;  // --camera path:FILE
  std::optional<CameraPlanner> camera;     // every view of the clip, checked
  SceneSettings scene;                     // its trail_include is the writers' to set
  std::string template_text;               // --template, which declares KF_Object
  Scenery scenery;                         // its block (input/scenery.hpp), or the defaults
  std::unique_ptr<const GltfMesh> mesh;    // --gltf-mesh, checked; none for the glider
};

// Reads every input the options name (an --ease table, the keyframes, the template, a
// --camera path, a --gltf-mesh model), checks them and plans the animation. Diagnostics go to `messages`,
// as --quiet and --werror ask; nothing is returned when an input has errors (each
// reported at its line). Throws RunError (UsageError) for what is not tied to a line:
// a file that cannot be read, a template without KF_Object, too many frames, a
// --gltf-mesh that is not a glTF model with a mesh, a camera that cannot keep clear of
// the object.
std::unique_ptr<const PlannedAnimation> load_animation(const AnimationOptions& options,
                                                       std::ostream& messages);

// The file name `path` is included under from a scene ("template", "trail": `what`,
// for the message); RunError when POV-Ray's string literal cannot hold it.
std::string include_file_name(const std::string& path, const char* what);

}  // namespace keyframe
