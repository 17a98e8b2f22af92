// camera_check DIR PREFIX [--subframes] CHECK...
//
// Reads the frames DIR/PREFIX<digits>.pov as POV-Ray would see them (the declared
// numbers) and checks the camera against its definition, computing every expectation
// here from the object's pose read back from KF_Transform, never from keyframe's
// camera code. --subframes: the sub-frame scenes PREFIX<digits>_sKK.pov too (for the
// checks of one scene at a time: aim, framing). Checks (any number, each printing what
// it measured):
//   aim               every frame looks at the object's origin (1e-9)
//   fixed-aim         every frame looks at KF_Path_Center (1e-9)
//   smoother RATIO    the camera location's largest second difference is at most RATIO
//                     times the object's
//   turn DEGREES      the view direction turns at most DEGREES from frame to frame
//   level             every frame's sky is world up, <0, 1, 0>: no roll
//   bounds            KF_Camera_Min and KF_Camera_Max are the box of every frame's
//                     KF_Camera_Location (1e-9)
//   sky DEGREES       the screen's up direction (from the sky and the view, as POV-Ray
//                     builds it) turns at most DEGREES from frame to frame: no flip
//   behind FRACTION   on at least FRACTION of the frames where the object moves, the
//                     camera is behind it: the view, seen from above, is within 45
//                     degrees of the direction of travel
//   keys FILE         the camera is at every key of the camera path FILE (t, x, y, z) at
//                     its time (1e-9); every key time must be a frame's
//   framing F         the object's bounding sphere fills F of the image height, computed
//                     from the written lens (the exact size of a sphere on the axis)
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "checker.hpp"
#include "scene_text.hpp"
#include "vec3.hpp"

namespace {

using V = keyframe::test::V3;
double angle_degrees(V a, V b) { return std::atan2(norm(cross(a, b)), dot(a, b)) * 180 / M_PI; }

struct Frame {
  std::string name;
  double time = 0, angle = 0, radius = 0, aspect = 0;
  V object, location, look_at, sky, centre, camera_min, camera_max;
};

std::vector<double> numbers_in(const std::string& text) {
  std::vector<double> out;
  std::string cleaned = text;
  for (char& c : cleaned) {
    if (c == '<' || c == '>' || c == ',' || c == ';' || c == '}' || c == '{') c = ' ';
  }
  std::istringstream in(cleaned);
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end != token.c_str() && *end == '\0') out.push_back(value);
  }
  return out;
}

bool read_frame(const std::filesystem::path& path, Frame& frame) {
  std::ifstream in(path);
  std::string line;
  std::map<std::string, std::vector<double>> declared;
  while (std::getline(in, line)) {
    const std::string prefix = "#declare ";
    if (line.compare(0, prefix.size(), prefix) == 0) {
      const std::size_t equals = line.find(" = ");
      const std::string name = line.substr(prefix.size(), equals - prefix.size());
      declared[name] = numbers_in(line.substr(equals + 3));
      // A sub-frame's camera is written out (to take its sub-pixel offset), its right
      // vector declared as a unit vector times the aspect.
      if (name == "KF_Camera_Right")
        frame.aspect = numbers_in(line.substr(line.rfind('*') + 1)).at(0);
    } else if (line.compare(0, 10, "  right x ") == 0) {
      frame.aspect = numbers_in(line.substr(line.find('*') + 1)).at(0);
    }
  }
  const auto vec = [&](const char* name) {
    const std::vector<double>& v = declared.at(name);
    return V{v.at(0), v.at(1), v.at(2)};
  };
  try {
    frame.name = path.filename().string();
    frame.time = declared.at("KF_Time").at(0);
    const std::vector<double>& m = declared.at("KF_Transform");
    frame.object = {m.at(9), m.at(10), m.at(11)};  // the pose's translation
    frame.location = vec("KF_Camera_Location");
    frame.look_at = vec("KF_Camera_Look_At");
    frame.sky = vec("KF_Camera_Sky");
    frame.centre = vec("KF_Path_Center");
    frame.camera_min = vec("KF_Camera_Min");
    frame.camera_max = vec("KF_Camera_Max");
    frame.angle = declared.at("KF_Camera_Angle").at(0);
    frame.radius = declared.at("KF_Object_Radius").at(0);
  } catch (const std::exception&) {
    std::cerr << path << ": a KF_ declaration is missing\n";
    return false;
  }
  return true;
}

// The up direction POV-Ray builds: the sky made perpendicular to the view.
V screen_up(const Frame& f) {
  const V w = (f.look_at - f.location) * (1 / norm(f.look_at - f.location));
  const V up = f.sky - w * dot(f.sky, w);
  return up * (1 / norm(up));
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{"camera_check", "DIR PREFIX [--subframes] CHECK..."};
  checker.expect_at_least(argc, 3);
  const std::filesystem::path dir = argv[1];
  const std::string prefix = argv[2];
  std::vector<std::filesystem::path> paths = keyframe::test::frame_files(dir, prefix);
  int first_check = 3;
  if (std::string(argv[3]) == "--subframes") {
    ++first_check;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      const std::size_t mark = name.size() - 8;  // _sKK.pov
      if (name.size() > prefix.size() + 8 && name.compare(0, prefix.size(), prefix) == 0 &&
          name.compare(mark, 2, "_s") == 0 && name.compare(name.size() - 4, 4, ".pov") == 0 &&
          name.find_first_not_of("0123456789", prefix.size()) == mark) {
        paths.push_back(entry.path());
      }
    }
    std::sort(paths.begin(), paths.end());
  }
  std::vector<Frame> frames(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (!read_frame(paths[i], frames[i])) return 1;
  }
  if (frames.size() < 3) {
    std::cerr << "camera_check: only " << frames.size() << " frames in " << dir << "\n";
    return 1;
  }
  bool ok = true;
  for (int a = first_check; a < argc; ++a) {
    const std::string check = argv[a];
    if (check == "level") {
      int rolled = 0;
      for (const Frame& f : frames) rolled += f.sky.x != 0 || f.sky.y != 1 || f.sky.z != 0;
      std::cout << "level: " << rolled << " frames with a sky other than <0, 1, 0>"
                << (rolled == 0 ? ": ok\n" : ": FAIL\n");
      ok = ok && rolled == 0;
      continue;
    }
    if (check == "bounds") {
      V lo = frames[0].location, hi = frames[0].location;
      for (const Frame& f : frames) {
        lo = {std::min(lo.x, f.location.x), std::min(lo.y, f.location.y),
              std::min(lo.z, f.location.z)};
        hi = {std::max(hi.x, f.location.x), std::max(hi.y, f.location.y),
              std::max(hi.z, f.location.z)};
      }
      double worst = 0;
      for (const Frame& f : frames) {
        worst = std::max({worst, norm(f.camera_min - lo), norm(f.camera_max - hi)});
      }
      const bool pass = worst <= 1e-9;
      std::cout << "bounds: KF_Camera_Min and KF_Camera_Max within " << worst
                << " of the camera's locations' box" << (pass ? ": ok\n" : ": FAIL\n");
      ok = ok && pass;
      continue;
    }
    if (check == "aim" || check == "fixed-aim") {
      double worst = 0;
      for (const Frame& f : frames) {
        worst = std::max(worst, norm(f.look_at - (check == "aim" ? f.object : f.centre)));
      }
      const bool pass = worst <= 1e-9;
      std::cout << check << ": the look-at is at most " << worst << " from "
                << (check == "aim" ? "the object" : "the path's centre")
                << (pass ? ": ok\n" : ": FAIL\n");
      ok = ok && pass;
      continue;
    }
    // Named as the header names them, so that a refusal points at the word to fix.
    const char* limit_name = check == "smoother"                 ? "RATIO"
                             : check == "turn" || check == "sky" ? "DEGREES"
                             : check == "behind"                 ? "FRACTION"
                             : check == "framing"                ? "F"
                                                                 : nullptr;
    if (!limit_name && check != "keys") {
      std::cerr << "camera_check: unknown check '" << check << "'\n";
      return 2;
    }
    if (++a >= argc) checker.usage(check + " needs a value");
    const double limit = limit_name ? checker.number(argv[a], check + "'s " + limit_name) : 0;
    if (check == "smoother") {
      double object = 0, camera = 0;
      for (std::size_t i = 1; i + 1 < frames.size(); ++i) {
        object = std::max(object,
                          norm(frames[i + 1].object + frames[i - 1].object - frames[i].object * 2));
        camera = std::max(
            camera, norm(frames[i + 1].location + frames[i - 1].location - frames[i].location * 2));
      }
      const bool pass = object > 0 && camera <= limit * object;
      std::cout << "smoother: largest second difference " << camera << " for the camera, " << object
                << " for the object (ratio " << camera / object << ", at most " << limit << ")"
                << (pass ? ": ok\n" : ": FAIL\n");
      ok = ok && pass;
    } else if (check == "turn" || check == "sky") {
      double worst = 0;
      for (std::size_t i = 1; i < frames.size(); ++i) {
        const Frame &p = frames[i - 1], &f = frames[i];
        worst = std::max(worst, check == "turn"
                                    ? angle_degrees(p.look_at - p.location, f.look_at - f.location)
                                    : angle_degrees(screen_up(p), screen_up(f)));
      }
      const bool pass = worst <= limit;
      std::cout << check << ": at most " << worst << " degrees from frame to frame (limit " << limit
                << ")" << (pass ? ": ok\n" : ": FAIL\n");
      ok = ok && pass;
    } else if (check == "behind") {
      int moving = 0, behind = 0;
      double extent = 0;
      for (const Frame& f : frames) extent = std::max(extent, norm(f.object - frames[0].object));
      for (std::size_t i = 1; i + 1 < frames.size(); ++i) {
        V travel = frames[i + 1].object - frames[i - 1].object;
        travel.y = 0;
        if (norm(travel) <= 1e-9 * std::max(extent, 1.0)) continue;
        ++moving;
        V view = frames[i].look_at - frames[i].location;
        view.y = 0;
        if (angle_degrees(view, travel) <= 45) ++behind;
      }
      const double share = moving > 0 ? double(behind) / moving : 0;
      const bool pass = moving > 0 && share >= limit;
      std::cout << "behind: " << behind << " of " << moving << " moving frames (" << share * 100
                << " %, at least " << limit * 100 << " %)" << (pass ? ": ok\n" : ": FAIL\n");
      ok = ok && pass;
    } else if (check == "keys") {
      std::ifstream in(argv[a]);
      std::string line;
      int keys = 0, found = 0;
      double worst = 0;
      while (std::getline(in, line)) {
        line = line.substr(0, line.find('#'));
        const std::vector<double> v = numbers_in(line);
        if (v.size() != 4) continue;
        ++keys;
        for (const Frame& f : frames) {
          if (std::fabs(f.time - v[0]) > 1e-9) continue;
          ++found;
          worst = std::max(worst, norm(f.location - V{v[1], v[2], v[3]}));
        }
      }
      const bool pass = keys > 0 && found == keys && worst <= 1e-9;
      std::cout << "keys: " << found << " of " << keys
                << " camera keys fall on frames, the camera at most " << worst << " from them"
                << (pass ? ": ok\n" : ": FAIL\n");
      ok = ok && pass;
    } else if (check == "framing") {
      // The sphere on the view axis at distance d, through a vertical half angle whose
      // tangent is POV-Ray's tan(angle / 2) / aspect: its silhouette cone has half
      // angle asin(r / d), so it spans tan(asin(r / d)) / tan(v / 2) of the height.
      // A camera inside the sphere (d <= r) frames nothing: that fails too.
      double worst = 0;
      for (const Frame& f : frames) {
        const double d = norm(f.object - f.location);
        const double tan_half_vertical = std::tan(f.angle * M_PI / 360) / f.aspect;
        const double share = std::tan(std::asin(f.radius / d)) / tan_half_vertical;
        worst = d > f.radius ? std::max(worst, std::fabs(share - limit)) : INFINITY;
        if (std::isinf(worst)) break;
      }
      const bool pass = worst <= 1e-6;
      std::cout << "framing: every frame within " << worst << " of " << limit
                << (pass ? ": ok\n" : ": FAIL\n");
      ok = ok && pass;
    }
  }
  std::cout << frames.size() << (first_check == 3 ? " frames" : " scenes") << " checked"
            << (ok ? "" : ", FAILED") << "\n";
  return ok ? 0 : 1;
}
