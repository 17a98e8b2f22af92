// trail_check FRAME.pov TRAIL.inc PLAIN.ppm TRAIL.ppm TOLERANCE_PX
//
// Compares a frame rendered without --trail (PLAIN) and with it (TRAIL), both PPM
// (P6), and fails unless some pixels differ (the trail shows) and every pixel that
// differs has its centre within TOLERANCE_PX of the trail's projection: the polyline
// through KF_Trail_Points and the key markers at KF_Trail_Keys. A scene's include
// (KF_Trails_Points, KF_Trails_Keys) has a trail an object, and each must show: some
// changed pixels near it and near no other. The points are
// projected here, from the frame's camera as POV-Ray builds it (location, look_at,
// sky, `right x * ASPECT`, `up y`, horizontal `angle`), not by keyframe's code. A
// shadow, a reflection or a trail drawn in the wrong place changes pixels away from
// the projection.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "checker.hpp"
#include "scene_text.hpp"

namespace {

struct V {
  double x = 0, y = 0, z = 0;
};
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator*(V a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V unit(V a) { return a * (1 / std::sqrt(dot(a, a))); }

using keyframe::test::numbers_in;

struct Camera {
  V location, look_at, sky;
  double angle = 0, aspect = 0;
};

bool read_camera(const char* path, Camera& camera) {
  std::ifstream in(path);
  std::map<std::string, std::vector<double>> declared;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("#declare KF_Camera_", 0) == 0) {
      const std::size_t equals = line.find(" = ");
      declared[line.substr(9, equals - 9)] = numbers_in(line.substr(equals + 3));
    } else if (line.rfind("  right x * ", 0) == 0) {
      camera.aspect = std::atof(line.c_str() + 12);
    }
  }
  const auto vec = [&](const char* name, V& v) {
    const std::vector<double>& n = declared[name];
    if (n.size() != 3) return false;
    v = {n[0], n[1], n[2]};
    return true;
  };
  if (!vec("KF_Camera_Location", camera.location) || !vec("KF_Camera_Look_At", camera.look_at) ||
      !vec("KF_Camera_Sky", camera.sky) || declared["KF_Camera_Angle"].size() != 1 ||
      camera.aspect <= 0) {
    std::cerr << path << ": no camera declared\n";
    return false;
  }
  camera.angle = declared["KF_Camera_Angle"][0];
  return true;
}

// The positions of the array NAME in the trail include, one "<x, y, z>" a line: one
// list, or for a scene's KF_Trails_ arrays one list an object (each inner "array[").
std::vector<std::vector<V>> read_arrays(const char* path, const std::string& name) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::vector<V>> out;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("#declare " + name + " = array[", 0) == 0) {
      inside = true;
    } else if (inside && line == "}") {
      break;
    } else if (inside && line.rfind("  array[", 0) == 0) {
      out.emplace_back();
    } else if (inside) {
      const std::vector<double> n = numbers_in(line);
      if (n.size() != 3) continue;
      if (out.empty()) out.emplace_back();
      out.back().push_back({n[0], n[1], n[2]});
    }
  }
  return out;
}

struct P {
  double x, y;
};

double distance_to_segment(P p, P a, P b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  double s = length2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0;
  s = std::fmin(1, std::fmax(0, s));
  return std::hypot(p.x - (a.x + s * dx), p.y - (a.y + s * dy));
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{"trail_check",
                                        "FRAME.pov TRAIL.inc PLAIN.ppm TRAIL.ppm TOLERANCE_PX"};
  checker.expect_arguments(argc, {5});
  const double tolerance = checker.number(argv[5], "TOLERANCE_PX");
  Camera camera;
  if (!read_camera(argv[1], camera)) return 1;
  const keyframe::test::Image plain = checker.image(argv[3]), trail = checker.image(argv[4]);
  if (plain.width != trail.width || plain.height != trail.height) {
    std::cout << "trail_check: the two images differ in size: FAIL\n";
    return 1;
  }
  // A key file's one trail, or a scene's one an object.
  const std::string prefix =
      read_arrays(argv[2], "KF_Trails_Points").empty() ? "KF_Trail_" : "KF_Trails_";
  const std::vector<std::vector<V>> points = read_arrays(argv[2], prefix + "Points");
  const std::vector<std::vector<V>> keys = read_arrays(argv[2], prefix + "Keys");
  if (points.empty() || points.size() != keys.size()) {
    std::cout << "trail_check: " << argv[2] << " has no points or not as many keys: FAIL\n";
    return 1;
  }
  // POV-Ray's look_at camera: direction towards look_at, right = sky x direction
  // (left-handed), up = direction x right; `angle` spans the width.
  const V forward = unit(camera.look_at - camera.location);
  const V right = unit(cross(camera.sky, forward));
  const V up = cross(forward, right);
  const double half_width = std::tan(camera.angle * M_PI / 360);
  const double half_height = half_width / camera.aspect;
  bool behind = false;
  const auto project = [&](V world) {
    const V v = world - camera.location;
    const double depth = dot(v, forward);
    if (depth <= 0) behind = true;
    return P{(0.5 + dot(v, right) / depth / (2 * half_width)) * plain.width,
             (0.5 - dot(v, up) / depth / (2 * half_height)) * plain.height};
  };
  std::vector<std::vector<P>> lines(points.size()), markers(points.size());
  for (std::size_t o = 0; o < points.size(); ++o) {
    for (const V& p : points[o]) lines[o].push_back(project(p));
    for (const V& k : keys[o]) markers[o].push_back(project(k));
  }
  if (behind) {
    std::cout
        << "trail_check: part of the trail is behind the camera (choose another frame): FAIL\n";
    return 1;
  }
  // Each trail's distance from a pixel's centre.
  const auto distance = [&](std::size_t o, P centre) {
    const std::vector<P>& line = lines[o];
    double nearest = INFINITY;
    for (std::size_t i = 0; i < line.size(); ++i) {
      nearest = std::fmin(
          nearest, distance_to_segment(centre, line[i], line[i + 1 < line.size() ? i + 1 : i]));
    }
    for (const P& m : markers[o])
      nearest = std::fmin(nearest, std::hypot(centre.x - m.x, centre.y - m.y));
    return nearest;
  };
  long different = 0, outside = 0;
  // The changed pixels near each trail and no other: every object's trail must show.
  std::vector<long> alone(points.size(), 0);
  double farthest = 0;
  for (int y = 0; y < plain.height; ++y) {
    for (int x = 0; x < plain.width; ++x) {
      const std::size_t pixel = static_cast<std::size_t>(y) * plain.width + x;
      bool differs = false;
      for (int c = 0; c < 3; ++c)
        differs = differs || plain.channel(pixel, c) != trail.channel(pixel, c);
      if (!differs) continue;
      ++different;
      const P centre{x + 0.5, y + 0.5};
      double nearest = INFINITY;
      std::size_t near_count = 0, near_one = 0;
      for (std::size_t o = 0; o < points.size(); ++o) {
        const double d = distance(o, centre);
        nearest = std::fmin(nearest, d);
        if (d <= tolerance) ++near_count, near_one = o;
      }
      if (near_count == 1) ++alone[near_one];
      farthest = std::fmax(farthest, nearest);
      if (nearest > tolerance) ++outside;
    }
  }
  bool every_trail = true;
  for (const long n : alone) every_trail = every_trail && n > 0;
  const bool ok = different > 0 && outside == 0 && every_trail;
  std::cout << "trail_check: " << different << " pixels differ, " << outside
            << " of them more than " << tolerance
            << " px from the trail's projection (the farthest " << farthest << " px)";
  if (points.size() > 1) {
    std::cout << "; near one trail alone:";
    for (const long n : alone) std::cout << " " << n;
  }
  std::cout << (ok ? ": ok\n" : ": FAIL\n");
  return ok ? 0 : 1;
}
