// A scene file as parsed: which objects a scene holds, each with its key file and the
// optional words of its line, exactly as written and where (docs/file-format.md, "Scene
// files"). A pure function of the text: the paths are not resolved or opened here.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "keyframe/base/diagnostics.hpp"

namespace keyframe {

// A path as the scene file writes it, and where.
struct ScenePath {
  std::string path;
  SourcePosition where;
};

struct SceneObject {
  std::string name;               // letters, digits and '_', at most kMaxObjectNameLength bytes
  SourcePosition where;           // the `object` word
  ScenePath keys;                 // KEYFILE, as written (relative to the scene file's folder)
  std::optional<double> radius;   // `radius R`: finite, > 0; none: --object-radius
  std::optional<ScenePath> pov;   // `pov FILE`: an include that declares KF_Object
  std::optional<ScenePath> mesh;  // `mesh FILE`: a .glb/.gltf model
  double weight = 1;              // `weight W`: finite, >= 0
  // `translation MODE`, `rotation MODE`: this object's --translation and --rotation, as
  // written (load reads the word); none: the options'.
  std::optional<ScenePath> translation, rotation;
};

struct SceneFile {
  std::vector<SceneObject> objects;
};

// A NAME becomes part of POV-Ray identifiers: KF_<NAME>_Orientation is the longest
// (with _Transform, _Position, _Radius). POV-Ray 3.7 takes identifiers of up to 255
// characters (256 is "Parse Error: String too long"), so its limit is far off; 24 keeps
// the longest at 39 characters, under the 40 of POV-Ray's early versions, and keeps
// names short enough to read in messages and in the poses table.
constexpr std::size_t kMaxObjectNameLength = 24;

// True when the first word of `text` that is not in a comment (or blank) is `object`:
// INFILE is then a scene file, not a key file (a key file's first word is a number).
bool is_scene_file(std::string_view text);

// Every line of a scene file; every error reported (each at its line:col), not only the
// first, up to the key files' limit. Objects with errors are left out; callers look at
// diagnostics.has_errors().
SceneFile parse_scene_file(std::string_view text, Diagnostics& diagnostics);

}  // namespace keyframe
