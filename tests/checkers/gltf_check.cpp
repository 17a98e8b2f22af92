// gltf_check ASSET DIR PREFIX [OPTIONS]
//
// Reads the glTF 2.0 asset ASSET (.glb, or .gltf with its buffers) that keyframe --gltf
// wrote, samples every channel of its animation by glTF's own rules (glTF 2.0,
// Appendix C: STEP, LINEAR with slerp for rotations, CUBICSPLINE), written here and not
// taken from keyframe, and compares the result with the frames DIR/PREFIX<digits>.pov:
//   - at every frame's time, KF_Time minus the first frame's (as float32): each
//     object's node (translation and rotation, converted back to POV-Ray's axes)
//     against its transform in the frame: the node "object" against KF_Transform for a
//     key file alone, the node NAME against KF_NAME_Transform (radius KF_NAME_Radius)
//     for each object of a scene file; the default scene's roots are those nodes, in
//     the frames' order, and "camera"; and the node "camera" against KF_Camera_Location, the direction to
//     KF_Camera_Look_At, the right and up vectors POV-Ray builds from KF_Camera_Sky, its
//     yfov (animated through KHR_animation_pointer, or constant) against
//     KF_Camera_Angle and the frame's aspect ratio (`right x * ASPECT`), and its
//     aspectRatio against that aspect;
//   - the nodes' static translation and rotation (and the camera's static yfov) are the
//     first frame's pose; znear and zfar hold every object's bounding sphere;
//   - every channel sampled just before and after each of its keys and past both ends
//     gives finite values and unit quaternions; consecutive rotation keys are on one
//     side of the quaternion sphere, and not a half turn apart (glTF does not say which
//     way slerp turns then).
// Tolerances: positions 1e-5 of max(|expected|, the object's radius), directions and
// matrix entries 1e-5, angles 1e-5 relative.
//
// Axes: POV-Ray is left-handed, glTF right-handed, both y up. The asset is written with
// M = diag(1, 1, -1): positions p' = M p, rotations R' = M R M; so this reads back
// T = M T' and R = M R' M, and the camera's local +X, +Y and -Z map, through M, to
// POV-Ray's right, up and direction.
//
// Options:
//   --keys KEYS.csv     keyframe's --keys table (key,time,frame,x,y,z,qw,qx,qy,qz,
//                       after a first column `object` for a scene file)
//   --exact LIST        object channels written exactly from the keys (needs --keys),
//                       every object's from the table's rows of that object:
//                       `translation`, `rotation`, or `translation:cubic`. The sampler
//                       input is the keys' times (minus the first frame's, float32),
//                       LINEAR (CUBICSPLINE with :cubic), and each key's value is the key
//   --poses POSES.csv   keyframe's --poses table of a run over the same keys, at the
//                       frame rate or a higher one: each row's object's channels must
//                       equal its position and orientation, every channel at a frame's
//                       time and the exact ones (--exact) between the frames too
//   --baked LIST        channels sampled at the frame rate: LINEAR, one key a frame at
//                       the frame's time. `translation`, `rotation` (every object's),
//                       `camera-translation`, `camera-rotation`, `yfov`, or `camera`
//                       (its translation and rotation)
//   --no-axis-conversion, --mirror x|y|z
//                       read back with M = I, or with the named axis mirrored instead of
//                       z: only to show that a wrong conversion fails
// Prints one summary line and exits 0; on the first mismatch prints
// "gltf_check: frame N (t = T): WHAT: expected ..., got ..." and exits 1; 2 on bad usage.
#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "checker.hpp"
#include "scene_text.hpp"

namespace {

constexpr double kTolerance = 1e-5;
// |q . q'| below this for two LINEAR rotation keys: a half turn within 0.001 degrees,
// whose way round glTF leaves open.
constexpr double kHalfTurnTie = 1e-5;

// A failed check: the message is printed after "gltf_check: ".
struct Failure {
  std::string message;
};

[[noreturn]] void fail(const std::string& message) { throw Failure{message}; }

std::string format(double v) {
  std::ostringstream out;
  out << std::setprecision(10) << v;
  return out.str();
}
std::string format_short(double v) {
  std::ostringstream out;
  out << std::setprecision(2) << v;
  return out.str();
}

// ---- Vectors, quaternions, matrices -------------------------------------------------

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double norm(V3 a) { return std::sqrt(dot(a, a)); }
V3 normalized(V3 a) { return a * (1 / norm(a)); }
std::string format(V3 v) {
  return "<" + format(v.x) + ", " + format(v.y) + ", " + format(v.z) + ">";
}

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};
std::string format(const Quat& q) {
  return "(" + format(q.w) + ", " + format(q.x) + ", " + format(q.y) + ", " + format(q.z) + ")";
}

// m[row][column], acting on column vectors: column j is the image of axis j.
using M3 = std::array<std::array<double, 3>, 3>;

M3 matrix_of(const Quat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}
V3 apply(const M3& m, V3 v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
          m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}
std::string format(const M3& m) {
  std::string s = "[";
  for (int r = 0; r < 3; ++r) {
    s += (r ? "; " : "");
    for (int c = 0; c < 3; ++c) s += (c ? " " : "") + format(m[r][c]);
  }
  return s + "]";
}

// The reading-back conversion, a diagonal mirror (or the identity).
struct Axes {
  std::array<double, 3> m{1, 1, -1};
  double det() const { return m[0] * m[1] * m[2]; }
  V3 point(V3 p) const { return {m[0] * p.x, m[1] * p.y, m[2] * p.z}; }
  // R = M R' M
  M3 rotation(const M3& r) const {
    M3 out;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out[i][j] = m[i] * r[i][j] * m[j];
    return out;
  }
  // The quaternion of M R' M: its vector part is det(M) M v'.
  Quat quaternion(const Quat& q) const {
    const double d = det();
    return {q.w, d * m[0] * q.x, d * m[1] * q.y, d * m[2] * q.z};
  }
};

// ---- The frames ----------------------------------------------------------------------

// One object's pose in a frame: KF_Transform for a key file alone (the object named
// "object"), KF_<NAME>_Transform and KF_<NAME>_Radius for each object of a scene file.
struct Placed {
  std::string name;
  double radius = 0;
  M3 rotation{};
  V3 translation;
};

struct Frame {
  std::string name;
  double time = 0, angle = 0, radius = 0, aspect = 0;
  std::vector<Placed> objects;  // in the frame's order
  V3 location, look_at, sky;
};

std::vector<double> numbers_after(const std::string& text) {
  std::string cleaned = text;
  for (char& c : cleaned) {
    if (c == '<' || c == '>' || c == ',' || c == '}' || c == '{' || c == ';') c = ' ';
  }
  std::istringstream in(cleaned);
  std::vector<double> out;
  double v;
  while (in >> v) out.push_back(v);
  return out;
}

// The object a "#declare KF_Transform = " or "#declare KF_<NAME>_Transform = " line
// declares the pose of: "object" or NAME; empty for any other line.
std::string transform_of(const std::string& line) {
  const std::string prefix = "#declare KF_", suffix = "Transform = ";
  if (line.rfind(prefix, 0) != 0) return {};
  const std::size_t at = line.find(suffix, prefix.size());
  if (at == std::string::npos) return {};
  if (at == prefix.size()) return "object";
  if (line[at - 1] != '_') return {};
  const std::string name = line.substr(prefix.size(), at - 1 - prefix.size());
  return name.find_first_not_of(
             "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") == std::string::npos
             ? name
             : std::string();
}

// The rotation and translation of a transform's "matrix <...>".
void read_matrix(const Frame& frame, const std::string& line, Placed& placed) {
  const std::size_t at = line.find("matrix <");
  if (at == std::string::npos) fail(frame.name + ": " + placed.name + "'s transform has no matrix");
  const std::vector<double> m = numbers_after(line.substr(at + 7));
  if (m.size() != 12) fail(frame.name + ": " + placed.name + "'s matrix is not 12 numbers");
  // POV-Ray's matrix <a,b,c, d,e,f, g,h,i, tx,ty,tz> maps a row vector: its first
  // three triples are the images of x, y and z, the columns here.
  for (int axis = 0; axis < 3; ++axis)
    for (int row = 0; row < 3; ++row) placed.rotation[row][axis] = m[axis * 3 + row];
  placed.translation = {m[9], m[10], m[11]};
  // The reference must be a rotation, or comparing quaternions with it means nothing.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double d = 0;
      for (int k = 0; k < 3; ++k) d += placed.rotation[k][i] * placed.rotation[k][j];
      if (std::fabs(d - (i == j ? 1 : 0)) > 1e-8)
        fail(frame.name + ": " + placed.name + "'s transform is not a rotation");
    }
  }
}

Frame read_frame(const std::filesystem::path& path) {
  Frame frame;
  frame.name = path.filename().string();
  const auto declared = keyframe::test::read_declarations(path.string());
  const auto get = [&](const std::string& name, std::size_t n) {
    const auto found = declared.find(name);
    if (found == declared.end() || found->second.size() != n) {
      fail(frame.name + ": no " + name + " of " + std::to_string(n) + " numbers");
    }
    return found->second;
  };
  const auto vec = [&](const char* name) {
    const std::vector<double> v = get(name, 3);
    return V3{v[0], v[1], v[2]};
  };
  frame.time = get("KF_Time", 1)[0];
  frame.angle = get("KF_Camera_Angle", 1)[0];
  frame.radius = get("KF_Object_Radius", 1)[0];
  frame.location = vec("KF_Camera_Location");
  frame.look_at = vec("KF_Camera_Look_At");
  frame.sky = vec("KF_Camera_Sky");

  // The transforms' "matrix <...>" and the camera's "right x * ASPECT", from the text:
  // the declarations' reader takes numbers only.
  std::ifstream in(path);
  std::string line;
  bool have_aspect = false;
  while (std::getline(in, line)) {
    const std::string object = transform_of(line);
    if (!object.empty()) {
      Placed& placed = frame.objects.emplace_back();
      placed.name = object;
      placed.radius = object == "object" ? frame.radius : get("KF_" + object + "_Radius", 1)[0];
      read_matrix(frame, line, placed);
    }
    const std::size_t right = line.find("right x * ");
    if (right != std::string::npos && line.find("#declare") == std::string::npos) {
      const std::vector<double> a = numbers_after(line.substr(right + 10));
      if (a.size() != 1) fail(frame.name + ": cannot read the camera's right vector");
      frame.aspect = a[0];
      have_aspect = true;
    }
  }
  if (frame.objects.empty()) fail(frame.name + ": no KF_Transform, nor KF_<NAME>_Transform");
  if (!have_aspect) fail(frame.name + ": no `right x * ASPECT` in the camera");
  return frame;
}

// ---- CSV tables ----------------------------------------------------------------------

// A table of keyframe's: its numbers, and for a scene file each row's object (its
// first column, `object`); a key file alone's rows are all "object"'s.
struct Table : keyframe::test::CsvTable {
  std::vector<std::string> objects;  // each row's
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) fail("the table has no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  }
  // The rows of one object, in order.
  std::vector<std::vector<double>> rows_of(const std::string& object) const {
    std::vector<std::vector<double>> out;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (objects[i] == object) out.push_back(rows[i]);
    }
    return out;
  }
};

Table read_table(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) fail("cannot read " + path + ", or it is empty");
  Table table;
  table.header = keyframe::test::split_csv(line);
  const bool named = !table.header.empty() && table.header.front() == "object";
  if (named) table.header.erase(table.header.begin());
  while (std::getline(in, line)) {
    std::vector<std::string> fields = keyframe::test::split_csv(line);
    table.objects.push_back(named && !fields.empty() ? fields.front() : "object");
    if (named && !fields.empty()) fields.erase(fields.begin());
    std::vector<double> row;
    for (const std::string& field : fields) {
      char* end = nullptr;
      row.push_back(std::strtod(field.c_str(), &end));
      if (field.empty() || *end != '\0') fail(path + ": '" + field + "' is not a number");
    }
    if (row.size() != table.header.size())
      fail(path + ": a row of " + std::to_string(row.size()) + " numbers under " +
           std::to_string(table.header.size()) + " names");
    table.rows.push_back(std::move(row));
  }
  return table;
}

// ---- The asset -----------------------------------------------------------------------

// The JSON of the asset: animations are read from it directly, since tinygltf 2.7
// drops a channel with no target.node (a KHR_animation_pointer channel) while parsing.
nlohmann::json asset_json(const std::string& path, bool binary) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (binary) {
    const auto u32 = [&](std::size_t at) {
      std::uint32_t v = 0;
      if (at + 4 > bytes.size()) fail(path + ": a GLB cut short");
      std::memcpy(&v, bytes.data() + at, 4);  // little-endian, as the machine
      return v;
    };
    if (u32(0) != 0x46546C67u || u32(4) != 2) fail(path + ": not a GLB of glTF 2");
    if (u32(8) != bytes.size()) fail(path + ": the GLB header's length is not the file's");
    const std::uint32_t length = u32(12);
    if (u32(16) != 0x4E4F534Au || 20 + std::size_t{length} > bytes.size()) {
      fail(path + ": the GLB's first chunk is not its JSON");
    }
    bytes = bytes.substr(20, length);
  }
  try {
    return nlohmann::json::parse(bytes);
  } catch (const std::exception& e) {
    fail(path + ": " + e.what());
  }
}

// The numbers of an accessor, `components` per element, as doubles: floats, or
// normalized integers; with `indices`, unsigned integers as they are.
std::vector<double> read_accessor(const tinygltf::Model& model, int index, int type, int components,
                                  const std::string& what, bool indices = false) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size())) {
    fail(what + ": no accessor " + std::to_string(index));
  }
  const tinygltf::Accessor& a = model.accessors[index];
  if (a.type != type) fail(what + ": accessor " + std::to_string(index) + " has the wrong type");
  if (a.sparse.isSparse) fail(what + ": a sparse accessor (not read by this check)");
  if (a.bufferView < 0) fail(what + ": an accessor with no buffer view");
  const tinygltf::BufferView& view = model.bufferViews.at(a.bufferView);
  const tinygltf::Buffer& buffer = model.buffers.at(view.buffer);
  std::size_t size = 0;
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      size = 4;
      break;
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      size = 1;
      break;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      size = 2;
      break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      size = 4;
      break;
    default:
      fail(what + ": an accessor of an unexpected component type");
  }
  const bool is_float = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  if (indices) {
    if (is_float || a.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT || a.normalized) {
      fail(what + ": indices that are not unsigned integers");
    }
  } else if (!is_float &&
             (!a.normalized || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
    fail(what + ": integer values that are not normalized");
  }
  const std::size_t element = size * components;
  const std::size_t stride = view.byteStride ? view.byteStride : element;
  const std::size_t start = view.byteOffset + a.byteOffset;
  if (a.count == 0) fail(what + ": an empty accessor");
  if (a.byteOffset + stride * (a.count - 1) + element > view.byteLength ||
      view.byteOffset + view.byteLength > buffer.data.size()) {
    fail(what + ": accessor " + std::to_string(index) + " runs past its buffer");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < a.count; ++i) {
    const unsigned char* p = buffer.data.data() + start + i * stride;
    for (int c = 0; c < components; ++c, p += size) {
      double v = 0;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
          float f;
          std::memcpy(&f, p, 4);
          v = f;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE:
          v = std::max(static_cast<std::int8_t>(*p) / 127.0, -1.0);
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          v = indices ? *p : *p / 255.0;
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          std::uint32_t s;
          std::memcpy(&s, p, 4);
          v = s;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
          std::int16_t s;
          std::memcpy(&s, p, 2);
          v = std::max(s / 32767.0, -1.0);
          break;
        }
        default: {
          std::uint16_t s;
          std::memcpy(&s, p, 2);
          v = indices ? s : s / 65535.0;
        }
      }
      out.push_back(v);
    }
  }
  return out;
}

// One channel of the animation, with its sampler's keys.
struct Channel {
  std::string name;  // "object translation", ..., "camera yfov"
  std::string interpolation;
  int components = 0;
  bool rotation = false;
  std::vector<double> times;                // the input, float32 widened
  std::vector<std::vector<double>> values;  // per element (3 per key for CUBICSPLINE)
  bool cubic() const { return interpolation == "CUBICSPLINE"; }
  const std::vector<double>& value(std::size_t key) const {
    return values[cubic() ? 3 * key + 1 : key];
  }
};

double quat_dot(const std::vector<double>& a, const std::vector<double>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

// glTF 2.0, Appendix C: the channel's value at time t (the glTF (x, y, z, w) order for
// rotations, normalized for CUBICSPLINE).
std::vector<double> sample(const Channel& ch, double t) {
  const std::size_t n = ch.times.size();
  const int c = ch.components;
  if (t <= ch.times.front() || n == 1) return ch.value(0);
  if (t >= ch.times.back()) return ch.value(n - 1);
  // The key k with t_k <= t < t_{k+1}.
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(ch.times.begin(), ch.times.end(), t) -
                               ch.times.begin()) -
      1;
  const double td = ch.times[k + 1] - ch.times[k];
  const double u = (t - ch.times[k]) / td;
  const std::vector<double>& a = ch.value(k);
  const std::vector<double>& b = ch.value(k + 1);
  std::vector<double> out(c);
  if (ch.interpolation == "STEP") return a;
  if (ch.interpolation == "LINEAR") {
    if (!ch.rotation) {
      for (int i = 0; i < c; ++i) out[i] = (1 - u) * a[i] + u * b[i];
      return out;
    }
    // slerp(a, b, u) on the shorter arc: s = sign(a . b); the angle between a and s b
    // as 2 atan2(|a - s b|, |a + s b|), which keeps small angles exact.
    const double d = quat_dot(a, b);
    const double s = d < 0 ? -1 : 1;
    double minus = 0, plus = 0;
    for (int i = 0; i < 4; ++i) {
      minus += (a[i] - s * b[i]) * (a[i] - s * b[i]);
      plus += (a[i] + s * b[i]) * (a[i] + s * b[i]);
    }
    const double angle = 2 * std::atan2(std::sqrt(minus), std::sqrt(plus));
    double wa = 1 - u, wb = u;
    if (std::sin(angle) > 1e-12) {
      wa = std::sin(angle * (1 - u)) / std::sin(angle);
      wb = std::sin(angle * u) / std::sin(angle);
    }
    for (int i = 0; i < 4; ++i) out[i] = wa * a[i] + s * wb * b[i];
    return out;
  }
  // CUBICSPLINE: Hermite with the out-tangent of k and the in-tangent of k + 1, both in
  // units per second.
  const std::vector<double>& out_tangent = ch.values[3 * k + 2];
  const std::vector<double>& in_tangent = ch.values[3 * (k + 1)];
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2,
               h11 = u3 - u2;
  for (int i = 0; i < c; ++i) {
    out[i] = h00 * a[i] + td * h10 * out_tangent[i] + h01 * b[i] + td * h11 * in_tangent[i];
  }
  if (ch.rotation) {
    double len = 0;
    for (double v : out) len += v * v;
    len = std::sqrt(len);
    if (!(len > 1e-6))
      fail(ch.name + ": a CUBICSPLINE rotation of length " + format(len) + " at t = " + format(t));
    for (double& v : out) v /= len;
  }
  return out;
}

V3 as_v3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }
Quat as_quat(const std::vector<double>& v) { return {v[3], v[0], v[1], v[2]}; }  // glTF: x, y, z, w

// ---- The checks ----------------------------------------------------------------------

struct Errors {
  double position = 0, rotation = 0, camera = 0, yfov = 0, aspect = 0;
  double between_position = 0, between_rotation = 0;
};

// Relative position error: |got - expected| / max(|expected|, radius).
double position_error(V3 got, V3 expected, double radius) {
  return norm(got - expected) / std::max(norm(expected), radius);
}
double largest_difference(V3 a, V3 b) {
  return std::max({std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
}
double largest_difference(const M3& a, const M3& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::max(d, std::fabs(a[i][j] - b[i][j]));
  return d;
}
// The two signs of a quaternion are one rotation: the smaller componentwise difference.
double quaternion_difference(const Quat& a, const Quat& b) {
  const double plus = std::max(
      {std::fabs(a.w - b.w), std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
  const double minus = std::max(
      {std::fabs(a.w + b.w), std::fabs(a.x + b.x), std::fabs(a.y + b.y), std::fabs(a.z + b.z)});
  return std::min(plus, minus);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

const keyframe::test::Checker checker{
    "gltf_check",
    "ASSET.glb|ASSET.gltf DIR PREFIX [--keys KEYS.csv --exact LIST]\n"
    "                  [--poses POSES.csv] [--baked LIST] [--no-axis-conversion]\n"
    "                  [--mirror x|y|z]"};

int run(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::vector<std::string> positional;
  std::string keys_path, poses_path;
  std::map<std::string, bool> exact;  // object channel -> cubic
  std::set<std::string> baked;
  Axes axes;
  std::string axes_name = "z";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) checker.usage(a + " needs a value");
      return args[++i];
    };
    if (a == "--keys") {
      keys_path = value();
    } else if (a == "--poses") {
      poses_path = value();
    } else if (a == "--exact") {
      for (const std::string& item : split_list(value())) {
        if (item == "translation" || item == "rotation") {
          exact[item] = false;
        } else if (item == "translation:cubic") {
          exact["translation"] = true;
        } else {
          checker.usage("--exact takes translation, rotation or translation:cubic, not " + item);
        }
      }
    } else if (a == "--baked") {
      for (const std::string& item : split_list(value())) {
        if (item == "camera") {
          baked.insert({"camera-translation", "camera-rotation"});
        } else if (item == "translation" || item == "rotation" || item == "camera-translation" ||
                   item == "camera-rotation" || item == "yfov") {
          baked.insert(item);
        } else {
          checker.usage(
              "--baked takes translation, rotation, camera-translation, "
              "camera-rotation, camera or yfov, not " +
              item);
        }
      }
    } else if (a == "--no-axis-conversion") {
      axes.m = {1, 1, 1};
      axes_name = "none";
    } else if (a == "--mirror") {
      const std::string axis = value();
      if (axis != "x" && axis != "y" && axis != "z") checker.usage("--mirror takes x, y or z");
      axes.m = {1, 1, 1};
      axes.m[axis[0] - 'x'] = -1;
      axes_name = axis;
    } else if (a.rfind("--", 0) == 0) {
      checker.usage("unknown option " + a);
    } else {
      positional.push_back(a);
    }
  }
  if (positional.size() != 3) checker.usage("expected ASSET DIR PREFIX");
  if (!exact.empty() && keys_path.empty()) checker.usage("--exact needs --keys");
  for (const auto& [name, cubic] : exact) {
    if (baked.count(name)) checker.usage("an object's " + name + " cannot be both exact and baked");
  }
  const std::string asset_path = positional[0];

  // The frames.
  std::vector<Frame> frames;
  for (const auto& path : keyframe::test::frame_files(positional[1], positional[2])) {
    frames.push_back(read_frame(path));
  }
  if (frames.empty()) fail("no frames " + positional[1] + "/" + positional[2] + "NNNN.pov");
  const double t0 = frames.front().time;
  const auto gltf_time = [&](double time) {
    return static_cast<double>(static_cast<float>(time - t0));
  };

  // The asset.
  std::string extension = std::filesystem::path(asset_path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension != ".glb" && extension != ".gltf") fail(asset_path + ": neither .glb nor .gltf");
  const bool binary = extension == ".glb";
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int,
                           const unsigned char*, int, void*) { return true; },
                        nullptr);
  std::string error, warning;
  const bool loaded = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, asset_path)
                             : loader.LoadASCIIFromFile(&model, &error, &warning, asset_path);
  if (!loaded) fail(asset_path + ": tinygltf cannot load it: " + error);
  const nlohmann::json json = asset_json(asset_path, binary);

  // The scene: a root node for each object the frames place, named as they name it
  // ("object" for a key file alone), in their order, then camera.
  const std::vector<Placed>& placed = frames.front().objects;
  const int scene_index = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (!json.contains("scene")) fail("the asset names no default scene");
  if (scene_index >= static_cast<int>(model.scenes.size())) fail("no default scene");
  const std::vector<int>& roots = model.scenes[scene_index].nodes;
  std::string expected_roots;
  for (const Placed& p : placed) expected_roots += p.name + ", ";
  expected_roots += "camera";
  std::string got_roots;
  for (int n : roots) got_roots += (got_roots.empty() ? "" : ", ") + model.nodes.at(n).name;
  if (got_roots != expected_roots) {
    fail("the default scene's root nodes are " + got_roots + ", not the frames' " + expected_roots);
  }
  const std::vector<int> object_nodes(roots.begin(), roots.end() - 1);
  const int camera_node = roots.back();
  const auto object_index = [&](int node) {
    const auto it = std::find(object_nodes.begin(), object_nodes.end(), node);
    return it == object_nodes.end() ? -1 : static_cast<int>(it - object_nodes.begin());
  };
  const tinygltf::Node& camera = model.nodes[camera_node];
  std::vector<const tinygltf::Node*> checked_nodes = {&camera};
  for (int n : object_nodes) checked_nodes.push_back(&model.nodes[n]);
  for (const tinygltf::Node* node : checked_nodes) {
    if (!node->matrix.empty())
      fail("node " + node->name + " has a matrix (translation and rotation expected)");
    if (!node->scale.empty() &&
        (node->scale[0] != 1 || node->scale[1] != 1 || node->scale[2] != 1)) {
      fail("node " + node->name + " is scaled");
    }
    if (node != &camera && node->mesh < 0 && node->children.empty())
      fail("node " + node->name + " has neither a mesh nor children");
  }
  if (camera.camera < 0 || camera.camera >= static_cast<int>(model.cameras.size())) {
    fail("node camera has no camera");
  }
  const tinygltf::Camera& lens = model.cameras[camera.camera];
  if (lens.type != "perspective") fail("the camera is " + lens.type + ", not perspective");
  const std::string yfov_pointer =
      "/cameras/" + std::to_string(camera.camera) + "/perspective/yfov";

  // The animation's channels, from the JSON: the first animation is keyframe's. A
  // --gltf-mesh's own animations may follow it, moving the mesh's nodes only.
  if (!json.contains("animations") || json["animations"].empty())
    fail("the asset has no animation");
  const nlohmann::json& animation = json["animations"][0];
  const std::size_t other_animations = json["animations"].size() - 1;
  for (std::size_t a = 1; a < json["animations"].size(); ++a) {
    for (const nlohmann::json& c :
         json["animations"][a].value("channels", nlohmann::json::array())) {
      const nlohmann::json& target = c.at("target");
      const int node = target.value("node", -1);
      std::string pointer;
      if (target.contains("extensions") && target["extensions"].contains("KHR_animation_pointer")) {
        pointer = target["extensions"]["KHR_animation_pointer"].value("pointer", "");
      }
      const auto points_at = [&](const std::string& prefix) {
        return pointer.rfind(prefix, 0) == 0;
      };
      for (int keyframes : roots) {
        if (node == keyframes || points_at("/nodes/" + std::to_string(keyframes) + "/") ||
            points_at("/cameras/" + std::to_string(camera.camera) + "/")) {
          fail("animation " + std::to_string(a) + " moves an object or the camera too");
        }
      }
    }
  }
  std::map<std::string, Channel> channels;  // by name
  bool pointer_used = false;
  for (const nlohmann::json& c : animation.at("channels")) {
    const nlohmann::json& target = c.at("target");
    const std::string path = target.at("path").get<std::string>();
    std::string name;
    int components = 3;
    bool is_rotation = false;
    if (path == "pointer") {
      if (target.contains("node")) fail("a pointer channel with a target.node");
      std::string pointer;
      try {
        pointer =
            target.at("extensions").at("KHR_animation_pointer").at("pointer").get<std::string>();
      } catch (const std::exception&) {
        fail("a pointer channel without extensions.KHR_animation_pointer.pointer");
      }
      if (pointer != yfov_pointer)
        fail("a pointer channel to " + pointer + ", not " + yfov_pointer);
      name = "camera yfov";
      components = 1;
      pointer_used = true;
    } else {
      if (!target.contains("node")) fail("a " + path + " channel without a node");
      const int node = target["node"].get<int>();
      const int object = object_index(node);
      const std::string who = object >= 0           ? placed[object].name
                              : node == camera_node ? "camera"
                                                    : "";
      if (who.empty())
        fail("a channel animates node " + std::to_string(node) + ", neither an object nor camera");
      if (path != "translation" && path != "rotation") fail("a " + path + " channel on " + who);
      name = who + " " + path;
      is_rotation = path == "rotation";
      components = is_rotation ? 4 : 3;
    }
    if (channels.count(name)) fail("two channels animate the " + name);
    const nlohmann::json& sampler = animation.at("samplers").at(c.at("sampler").get<std::size_t>());
    Channel ch;
    ch.name = name;
    ch.components = components;
    ch.rotation = is_rotation;
    ch.interpolation = sampler.value("interpolation", std::string("LINEAR"));
    if (ch.interpolation != "LINEAR" && ch.interpolation != "STEP" &&
        ch.interpolation != "CUBICSPLINE") {
      fail(name + ": interpolation " + ch.interpolation);
    }
    ch.times = read_accessor(model, sampler.at("input").get<int>(), TINYGLTF_TYPE_SCALAR, 1,
                             name + " input");
    if (model.accessors[sampler["input"].get<int>()].componentType !=
        TINYGLTF_COMPONENT_TYPE_FLOAT) {
      fail(name + ": the input is not float");
    }
    const int type = components == 1   ? TINYGLTF_TYPE_SCALAR
                     : components == 3 ? TINYGLTF_TYPE_VEC3
                                       : TINYGLTF_TYPE_VEC4;
    const std::vector<double> flat =
        read_accessor(model, sampler.at("output").get<int>(), type, components, name + " output");
    for (std::size_t i = 0; i < flat.size(); i += components) {
      ch.values.emplace_back(flat.begin() + i, flat.begin() + i + components);
    }
    const std::size_t per_key = ch.cubic() ? 3 : 1;
    if (ch.values.size() != ch.times.size() * per_key) {
      fail(name + ": " + std::to_string(ch.values.size()) + " output elements for " +
           std::to_string(ch.times.size()) + " keys (" + ch.interpolation + ")");
    }
    for (std::size_t k = 0; k + 1 < ch.times.size(); ++k) {
      if (!(ch.times[k] < ch.times[k + 1]))
        fail(name + ": key times not increasing at key " + std::to_string(k));
    }
    for (const auto& v : ch.values) {
      for (double x : v) {
        if (!std::isfinite(x)) fail(name + ": a value that is not finite");
      }
    }
    if (is_rotation && !ch.cubic()) {
      for (std::size_t k = 0; k < ch.values.size(); ++k) {
        const double len = std::sqrt(quat_dot(ch.values[k], ch.values[k]));
        if (std::fabs(len - 1) > kTolerance)
          fail(name + ": key " + std::to_string(k) + " is not a unit quaternion");
      }
    }
    // Keys a half turn apart (q . q' = 0) leave slerp's "shorter arc" undefined (the
    // spec's sign dot / |dot|): viewers may turn either way, and float32 rounding of a
    // near tie picks one at random. And each key on the side of the one before it
    // (q . q' > 0): glTF's slerp would take the short way anyway, but a viewer that
    // interpolates the components (an importer's curves) would turn the long way.
    if (is_rotation && ch.interpolation != "STEP") {
      for (std::size_t k = 0; k + 1 < ch.times.size(); ++k) {
        const double d = quat_dot(ch.value(k), ch.value(k + 1));
        const std::string keys = name + ": keys " + std::to_string(k) + " and " +
                                 std::to_string(k + 1) + " (t = " + format(ch.times[k]) + " and " +
                                 format(ch.times[k + 1]) + " s)";
        if (std::fabs(d) < kHalfTurnTie) {
          fail(keys + " are a half turn apart (q . q' = " + format_short(d) +
               "): glTF's LINEAR slerp does not say which way that turns");
        }
        if (d < 0) {
          fail(keys +
               " are on opposite sides of the quaternion sphere (q . q' = " + format_short(d) +
               "): a viewer that does not pick the shorter arc turns the long way");
        }
      }
    }
    channels[name] = ch;
  }
  // Every channel's name, in the order the summary gives them.
  std::vector<std::string> channel_names;
  for (const Placed& p : placed) {
    channel_names.push_back(p.name + " translation");
    channel_names.push_back(p.name + " rotation");
  }
  channel_names.insert(channel_names.end(), {"camera translation", "camera rotation"});
  for (const std::string& needed : channel_names) {
    if (!channels.count(needed)) fail("no channel animates the " + needed);
  }
  channel_names.push_back("camera yfov");
  const auto in_list = [](const std::vector<std::string>& list, const std::string& s) {
    return std::find(list.begin(), list.end(), s) != list.end();
  };
  if (pointer_used) {
    if (!in_list(model.extensionsUsed, "KHR_animation_pointer"))
      fail("a pointer channel, but KHR_animation_pointer is not in extensionsUsed");
    if (in_list(model.extensionsRequired, "KHR_animation_pointer"))
      fail("KHR_animation_pointer is in extensionsRequired (it is optional)");
  }

  // The pose at a glTF time: channels sampled, converted back to POV-Ray's axes.
  struct Pose {
    std::vector<V3> translations;  // each object's
    std::vector<M3> rotations;
    V3 location, right, up, direction;
    double yfov;
  };
  const auto pose_at = [&](double t) {
    Pose p;
    for (const Placed& object : placed) {
      p.translations.push_back(
          axes.point(as_v3(sample(channels[object.name + " translation"], t))));
      p.rotations.push_back(
          axes.rotation(matrix_of(as_quat(sample(channels[object.name + " rotation"], t)))));
    }
    p.location = axes.point(as_v3(sample(channels["camera translation"], t)));
    const M3 view = matrix_of(as_quat(sample(channels["camera rotation"], t)));
    p.right = axes.point(apply(view, {1, 0, 0}));
    p.up = axes.point(apply(view, {0, 1, 0}));
    p.direction = axes.point(apply(view, {0, 0, -1}));
    p.yfov = channels.count("camera yfov") ? sample(channels["camera yfov"], t)[0]
                                           : lens.perspective.yfov;
    return p;
  };

  // Every frame.
  Errors errors;
  const auto expect_position = [&](std::size_t i, const std::string& what, V3 got, V3 expected,
                                   double radius, double& largest) {
    const double e = position_error(got, expected, radius);
    largest = std::max(largest, e);
    if (!(e <= kTolerance)) {
      fail("frame " + std::to_string(i) + " (t = " + format(frames[i].time) + "): " + what +
           ": expected " + format(expected) + ", got " + format(got) + " (error " +
           format_short(e) + " of " + format(std::max(norm(expected), radius)) + ")");
    }
  };
  const auto expect_direction = [&](std::size_t i, const char* what, V3 got, V3 expected,
                                    double& largest) {
    const double e = largest_difference(got, expected);
    largest = std::max(largest, e);
    if (!(e <= kTolerance)) {
      fail("frame " + std::to_string(i) + " (t = " + format(frames[i].time) + "): " + what +
           ": expected " + format(expected) + ", got " + format(got) + " (error " +
           format_short(e) + ")");
    }
  };
  const auto expect_ratio = [&](std::size_t i, const char* what, double got, double expected,
                                double& largest) {
    const double e = std::fabs(got - expected) / std::fabs(expected);
    largest = std::max(largest, e);
    if (!(e <= kTolerance)) {
      fail("frame " + std::to_string(i) + " (t = " + format(frames[i].time) + "): " + what +
           ": expected " + format(expected) + ", got " + format(got) + " (error " +
           format_short(e) + " relative)");
    }
  };
  const auto yfov_of = [](const Frame& f) {
    return 2 * std::atan(std::tan(f.angle * M_PI / 360) / f.aspect);
  };
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& f = frames[i];
    const Pose p = pose_at(gltf_time(f.time));
    if (f.objects.size() != placed.size()) fail(f.name + ": not the first frame's objects");
    for (std::size_t o = 0; o < placed.size(); ++o) {
      const Placed& object = f.objects[o];
      if (object.name != placed[o].name) fail(f.name + ": not the first frame's objects");
      expect_position(i, object.name + " translation", p.translations[o], object.translation,
                      object.radius, errors.position);
      const double e = largest_difference(p.rotations[o], object.rotation);
      errors.rotation = std::max(errors.rotation, e);
      if (!(e <= kTolerance)) {
        fail("frame " + std::to_string(i) + " (t = " + format(f.time) + "): " + object.name +
             " rotation: expected " + format(object.rotation) + ", got " + format(p.rotations[o]) +
             " (error " + format_short(e) + ")");
      }
      // The object's bounding sphere between the clipping planes.
      const double distance = norm(object.translation - f.location);
      if (!(lens.perspective.znear > 0 && distance - object.radius > lens.perspective.znear) ||
          (lens.perspective.zfar > 0 && !(distance + object.radius < lens.perspective.zfar))) {
        fail("frame " + std::to_string(i) + " (t = " + format(f.time) + "): " + object.name +
             "'s sphere (" + format(distance - object.radius) + " .. " +
             format(distance + object.radius) + " from the camera) is not within znear " +
             format(lens.perspective.znear) + " .. zfar " + format(lens.perspective.zfar));
      }
    }
    expect_position(i, "camera translation", p.location, f.location, f.radius, errors.camera);
    const V3 d = normalized(f.look_at - f.location);
    const V3 r = normalized(cross(f.sky, d));
    const V3 u = cross(d, r);
    expect_direction(i, "camera -Z (view direction)", p.direction, d, errors.camera);
    expect_direction(i, "camera +X (right)", p.right, r, errors.camera);
    expect_direction(i, "camera +Y (up)", p.up, u, errors.camera);
    expect_ratio(i, "camera yfov", p.yfov, yfov_of(f), errors.yfov);
    expect_ratio(i, "camera aspectRatio", lens.perspective.aspectRatio, f.aspect, errors.aspect);
  }

  // The nodes' static transforms: the first frame's pose.
  {
    const Frame& f = frames.front();
    const auto node_t = [](const tinygltf::Node& n) {
      return n.translation.empty() ? V3{}
                                   : V3{n.translation[0], n.translation[1], n.translation[2]};
    };
    const auto node_r = [](const tinygltf::Node& n) {
      return n.rotation.empty() ? Quat{}
                                : Quat{n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]};
    };
    double ignored = 0;
    for (std::size_t o = 0; o < placed.size(); ++o) {
      const tinygltf::Node& node = model.nodes[object_nodes[o]];
      const Placed& object = f.objects[o];
      expect_position(0, object.name + "'s static translation", axes.point(node_t(node)),
                      object.translation, object.radius, ignored);
      const M3 r = axes.rotation(matrix_of(node_r(node)));
      if (!(largest_difference(r, object.rotation) <= kTolerance)) {
        fail("frame 0 (t = " + format(f.time) + "): " + object.name +
             "'s static rotation: expected " + format(object.rotation) + ", got " + format(r));
      }
    }
    expect_position(0, "camera's static translation", axes.point(node_t(camera)), f.location,
                    f.radius, ignored);
    const M3 view = matrix_of(node_r(camera));
    expect_direction(0, "camera's static -Z", axes.point(apply(view, {0, 0, -1})),
                     normalized(f.look_at - f.location), ignored);
    expect_ratio(0, "camera's static yfov", lens.perspective.yfov, yfov_of(f), ignored);
  }

  // The object's triangles face the way their normals do: glTF's front faces wind
  // counter-clockwise, so a mesh mirrored into glTF's axes must have had its winding
  // flipped. Checked in each mesh's own space (a mirroring node transform flips the
  // winding rule and the normals alike), over every object's node and its descendants.
  std::size_t triangles = 0, facing_away = 0;
  std::vector<int> subtree = object_nodes;
  for (std::size_t i = 0; i < subtree.size(); ++i) {
    const tinygltf::Node& node = model.nodes.at(subtree[i]);
    subtree.insert(subtree.end(), node.children.begin(), node.children.end());
    if (subtree.size() > model.nodes.size()) fail("the objects' children form a cycle");
    if (node.mesh < 0) continue;
    for (const tinygltf::Primitive& primitive : model.meshes.at(node.mesh).primitives) {
      if (primitive.mode != TINYGLTF_MODE_TRIANGLES || !primitive.attributes.count("POSITION") ||
          !primitive.attributes.count("NORMAL")) {
        continue;
      }
      const std::string what = "mesh " + std::to_string(node.mesh);
      const std::vector<double> p = read_accessor(model, primitive.attributes.at("POSITION"),
                                                  TINYGLTF_TYPE_VEC3, 3, what + " POSITION");
      const std::vector<double> n = read_accessor(model, primitive.attributes.at("NORMAL"),
                                                  TINYGLTF_TYPE_VEC3, 3, what + " NORMAL");
      if (n.size() != p.size()) fail(what + ": not one normal a vertex");
      std::vector<double> index;
      if (primitive.indices >= 0) {
        index = read_accessor(model, primitive.indices, TINYGLTF_TYPE_SCALAR, 1, what + " indices",
                              true);
      } else {
        for (std::size_t v = 0; v < p.size() / 3; ++v) index.push_back(static_cast<double>(v));
      }
      const auto vertex = [&](const std::vector<double>& data, double i) {
        const std::size_t at = static_cast<std::size_t>(i) * 3;
        if (at + 2 >= data.size()) fail(what + ": an index past its vertices");
        return V3{data[at], data[at + 1], data[at + 2]};
      };
      for (std::size_t t = 0; t + 2 < index.size(); t += 3) {
        const V3 a = vertex(p, index[t]), b = vertex(p, index[t + 1]), c = vertex(p, index[t + 2]);
        const V3 wound = cross(b - a, c - a);
        const V3 na = vertex(n, index[t]), nb = vertex(n, index[t + 1]),
                 nc = vertex(n, index[t + 2]);
        const V3 normal{na.x + nb.x + nc.x, na.y + nb.y + nc.y, na.z + nb.z + nc.z};
        if (norm(wound) == 0 || norm(normal) == 0) continue;  // degenerate: no way to face
        ++triangles;
        if (dot(wound, normal) < 0) ++facing_away;
      }
    }
  }
  if (facing_away > 0) {
    fail("object mesh: " + std::to_string(facing_away) + " of " + std::to_string(triangles) +
         " triangles wind clockwise about their normals (glTF's front faces wind "
         "counter-clockwise)");
  }

  // Around every key and past both ends: finite, unit rotations.
  for (const auto& [name, ch] : channels) {
    std::vector<double> times = {ch.times.front() - 1, ch.times.back() + 1};
    for (double t : ch.times) {
      const double eps = 1e-4 * std::max(1.0, std::fabs(t));
      times.push_back(t - eps);
      times.push_back(t);
      times.push_back(t + eps);
    }
    for (double t : times) {
      const std::vector<double> v = sample(ch, t);
      for (double x : v) {
        if (!std::isfinite(x)) fail(name + ": not finite at t = " + format(t));
      }
      if (ch.rotation && std::fabs(std::sqrt(quat_dot(v, v)) - 1) > kTolerance) {
        fail(name + ": not a unit quaternion at t = " + format(t));
      }
      if (name == "camera yfov" && !(v[0] > 0 && v[0] < M_PI))
        fail(name + ": " + format(v[0]) + " at t = " + format(t));
    }
  }

  // Claims: baked channels hold one LINEAR key a frame, at the frame's time. A claim
  // about the object's channels is made of every object's.
  const auto claimed = [&](const std::string& item) {
    if (item == "camera-translation") return std::vector<std::string>{"camera translation"};
    if (item == "camera-rotation") return std::vector<std::string>{"camera rotation"};
    if (item == "yfov") return std::vector<std::string>{"camera yfov"};
    std::vector<std::string> names;
    for (const Placed& object : placed) names.push_back(object.name + " " + item);
    return names;
  };
  const auto same_time = [](double got, double expected) {
    const float e = static_cast<float>(expected);
    return static_cast<float>(got) == e || std::nextafter(e, INFINITY) == static_cast<float>(got) ||
           std::nextafter(e, -INFINITY) == static_cast<float>(got);
  };
  std::map<std::string, std::string> claim;  // channel name -> "exact" / "baked"
  for (const std::string& b : baked) {
    for (const std::string& name : claimed(b)) {
      if (!channels.count(name)) fail("--baked " + b + ": the asset has no " + name + " channel");
      const Channel& ch = channels[name];
      if (ch.interpolation != "LINEAR")
        fail(name + ": baked, but " + ch.interpolation + ", not LINEAR");
      if (ch.times.size() != frames.size()) {
        fail(name + ": baked, but " + std::to_string(ch.times.size()) + " keys for " +
             std::to_string(frames.size()) + " frames");
      }
      for (std::size_t i = 0; i < frames.size(); ++i) {
        if (!same_time(ch.times[i], frames[i].time - t0)) {
          fail(name + ": baked key " + std::to_string(i) + " at " + format(ch.times[i]) +
               " s, frame " + std::to_string(i) + " at " + format(frames[i].time - t0) + " s");
        }
      }
      claim[name] = "baked";
    }
  }

  // Claims: exact channels hold the keys themselves, each object's its own (the rows of
  // the key table that name it).
  if (!exact.empty()) {
    const Table keys = read_table(keys_path);
    const std::size_t kt = keys.column("time"), kx = keys.column("x"), kw = keys.column("qw");
    for (const auto& [which, cubic] : exact) {
      for (const Placed& object : placed) {
        const std::string name = object.name + " " + which;
        const std::vector<std::vector<double>> rows = keys.rows_of(object.name);
        const Channel& ch = channels[name];
        const std::string wanted = cubic ? "CUBICSPLINE" : "LINEAR";
        if (ch.interpolation != wanted)
          fail(name + ": exact, but " + ch.interpolation + ", not " + wanted);
        if (ch.times.size() != rows.size()) {
          fail(name + ": exact, but " + std::to_string(ch.times.size()) + " keys for the table's " +
               std::to_string(rows.size()));
        }
        for (std::size_t k = 0; k < rows.size(); ++k) {
          const std::vector<double>& row = rows[k];
          if (!same_time(ch.times[k], row[kt] - t0)) {
            fail(name + ": key " + std::to_string(k) + " at " + format(ch.times[k]) +
                 " s, the table's at " + format(row[kt] - t0) + " s");
          }
          if (which == "translation") {
            const V3 expected{row[kx], row[kx + 1], row[kx + 2]};
            const V3 got = axes.point(as_v3(ch.value(k)));
            if (!(position_error(got, expected, object.radius) <= kTolerance)) {
              fail(name + ": key " + std::to_string(k) + ": expected " + format(expected) +
                   ", got " + format(got));
            }
          } else {
            const Quat expected{row[kw], row[kw + 1], row[kw + 2], row[kw + 3]};
            const Quat got = axes.quaternion(as_quat(ch.value(k)));
            if (!(quaternion_difference(got, expected) <= kTolerance)) {
              fail(name + ": key " + std::to_string(k) + ": expected " + format(expected) +
                   ", got " + format(got));
            }
          }
        }
        claim[name] = "exact";
      }
    }
  }

  // A pose table's rows, each against its object's channels: at a frame's time every
  // channel (the baked ones hold the frames), between frames the exact ones.
  std::size_t pose_rows = 0, rows_between = 0;
  if (!poses_path.empty()) {
    const Table poses = read_table(poses_path);
    const std::size_t pt = poses.column("time"), px = poses.column("x"), pw = poses.column("qw");
    if (poses.rows.empty() || std::fabs(poses.rows.front()[pt] - t0) > 1e-9)
      fail(poses_path + ": its first row is not at the first frame's time");
    const auto at_a_frame = [&](double time) {
      const auto it = std::lower_bound(frames.begin(), frames.end(), time - 1e-9,
                                       [](const Frame& f, double t) { return f.time < t; });
      return it != frames.end() && std::fabs(it->time - time) <= 1e-9;
    };
    for (std::size_t i = 0; i < poses.rows.size(); ++i) {
      const std::vector<double>& row = poses.rows[i];
      const double t = gltf_time(row[pt]);
      const std::string where = poses_path.substr(poses_path.rfind('/') + 1) + " row " +
                                std::to_string(i) + " (t = " + format(row[pt]) + "): ";
      const auto object = std::find_if(placed.begin(), placed.end(),
                                       [&](const Placed& p) { return p.name == poses.objects[i]; });
      if (object == placed.end()) fail(where + "no node of object " + poses.objects[i]);
      const bool frame = at_a_frame(row[pt]);
      if (!frame) ++rows_between;
      if (frame || exact.count("translation")) {
        const V3 expected{row[px], row[px + 1], row[px + 2]};
        const V3 got = axes.point(as_v3(sample(channels[object->name + " translation"], t)));
        const double e = position_error(got, expected, object->radius);
        errors.between_position = std::max(errors.between_position, e);
        if (!(e <= kTolerance)) {
          fail(where + object->name + " translation: expected " + format(expected) + ", got " +
               format(got) + " (error " + format_short(e) + ")");
        }
      }
      if (frame || exact.count("rotation")) {
        const Quat expected{row[pw], row[pw + 1], row[pw + 2], row[pw + 3]};
        const Quat got = axes.quaternion(as_quat(sample(channels[object->name + " rotation"], t)));
        const double e = quaternion_difference(got, expected);
        errors.between_rotation = std::max(errors.between_rotation, e);
        if (!(e <= kTolerance)) {
          fail(where + object->name + " rotation: expected " + format(expected) + ", got " +
               format(got) + " (error " + format_short(e) + ")");
        }
      }
    }
    pose_rows = poses.rows.size();
  }

  std::ostringstream summary;
  summary << "gltf_check: " << frames.size() << " frame" << (frames.size() == 1 ? "" : "s") << ", "
          << channels.size() << " channels (";
  bool first = true;
  for (const std::string& name : channel_names) {
    if (!channels.count(name)) continue;
    const Channel& ch = channels[name];
    summary << (first ? "" : ", ") << name << " " << (claim.count(name) ? claim[name] + " " : "")
            << ch.interpolation << " " << ch.times.size() << " key"
            << (ch.times.size() == 1 ? "" : "s");
    first = false;
  }
  summary << ")";
  if (other_animations) summary << " and " << other_animations << " more animations of the mesh";
  summary << ", " << triangles << " triangles facing their normals, axes " << axes_name
          << ", largest error: position " << format_short(errors.position) << " relative, rotation "
          << format_short(errors.rotation) << ", camera " << format_short(errors.camera)
          << ", yfov " << format_short(errors.yfov)
          << (pointer_used ? " (animated)" : " (constant)");
  if (pose_rows) {
    summary << ". pose table (" << pose_rows << " rows, " << rows_between
            << " between frames): position " << format_short(errors.between_position)
            << ", rotation " << format_short(errors.between_rotation);
  }
  std::cout << summary.str() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const Failure& f) {
    std::cout << "gltf_check: " << f.message << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cout << "gltf_check: " << e.what() << "\n";
    return 1;
  }
}
