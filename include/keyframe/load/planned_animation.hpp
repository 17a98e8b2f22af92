// Load: from the input files and the options to a planned animation, written nowhere:
// the keys read and checked (input/), the curves through them and the frames' times
// (motion/), the camera planned over every frame and sub-frame (camera/), and what
// every scene shares. The writers (output/, gltf/) and any other consumer start here.
#pragma once

#include <cstdint>
#include <deque>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "keyframe/camera/camera.hpp"
#include "keyframe/camera/camera_path.hpp"
#include "keyframe/camera/camera_target.hpp"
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
  // INFILE was a scene file (input/scene_file.hpp): each frame declares every object's
  // pose under its name (KF_<NAME>_Position, ...) and places it. A key file alone is one
  // object, unnamed, and its frames are those keyframe has always written.
  bool named_objects = false;
  std::string template_include;  // as written in #include "...", relative to the frame
  // --trail: the trail include (trail_writer.hpp), included just before the template
  // so the template can draw it; empty without --trail, and the frame is as before.
  std::string trail_include;
  double aspect = 4.0 / 3.0;    // width / height: POV-Ray's `right`
  double object_radius = 1;     // the largest object's: what the template sizes its scenery by
  PathBounds path;              // over every object's path
  Vec3 camera_min, camera_max;  // the box of the camera's locations over the clip
  std::uint64_t frame_count = 1;
  // --motion-blur and --shutter (motion_blur.hpp). With sub-frames, each frame's own
  // scene says so in a comment (so that it changes, and its image is rendered again,
  // whenever the blur does); without, frames are as they always were.
  MotionBlur blur;
};

// One animated object: its keys, its curves, and what shows it.
struct PlannedObject {
  PlannedObject();
  ~PlannedObject();  // where GltfMesh is whole
  PlannedObject(const PlannedObject&) = delete;
  PlannedObject& operator=(const PlannedObject&) = delete;

  std::string name;         // the scene file's NAME; "object" for a key file alone
  SourcePosition where;     // its scene file line (for warnings about it); none alone
  std::string source_name;  // its keyframe file as messages name it ("<stdin>")
  std::optional<Track> track;
  std::optional<Interpolator> interpolator;  // over *track
  double radius = 1;  // its bounding sphere about its origin (--object-radius, or `radius`)
  double weight = 1;  // its share in the camera's framing; 0: not framed
  // A scene file's `translation` and `rotation`, over the options' for this object.
  std::optional<TranslationMode> translation;
  std::optional<RotationMode> rotation;
  // `pov FILE`: its name as the frame includes it, beside the frames as the template
  // is, and its text (which declares KF_Object for this object); empty: the template's
  // KF_Object.
  std::string pov_include, pov_path, pov_text;  // pov_path: as the options' paths are given
  // `mesh FILE`, or else --gltf-mesh (shared by every object without one), checked;
  // none: the glider.
  std::shared_ptr<const GltfMesh> mesh;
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
  std::string source_name;  // INFILE as messages name it ("<stdin>")
  // Every object, in the scene file's order; one for a key file alone. A deque, since
  // each object's interpolator refers to its own track: adding one moves no other.
  std::deque<PlannedObject> objects;
  FrameTiming timing;                      // from the earliest first key to the latest last key
  std::optional<CameraPath> keyed_camera;  // --camera path:FILE
  // Every object, in order, with its weight (chase:NAME, track:NAME: that one's alone).
  std::optional<CameraTarget> target;
  std::optional<CameraPlanner> camera;  // every view of the clip, checked
  SceneSettings scene;                  // its trail_include is the writers' to set
  std::string template_text;            // --template, which declares KF_Object
  Scenery scenery;                      // its block (input/scenery.hpp), or the defaults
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
