// group_smooth_check SIGMA_FRAMES GROUP.csv GROUP_RIGID.csv ONE.csv ONE_RIGID.csv
//
// The smoothness of a group's planned camera (--camera frame), from --poses tables at
// one fps: GROUP, the scene file's planned camera, and GROUP_RIGID, the same with
// --camera-smooth 0 (the camera at the group's raw aim and distance R D_1, which for
// one object is its path moved by a constant); ONE and ONE_RIGID the same for one
// object on the path of its smoothness test (examples/zigzag.key), as a control.
//
// The bound is that of a smoothing of sigma (docs/camera.md): a centred Gaussian of
// standard deviation sigma turns any change of a speed into a change spread over the
// Gaussian, so the smoothed signal's second derivative is at most the range of the raw
// one's speed over sigma sqrt(2 pi). The aim's path is so smoothed, and so is the
// reach's envelope (a running maximum, whose speed is some speed of R's, then the
// Gaussian), and in the scenes of the test the aim moves across the view and the
// dolly along it, so each is at most the rigid camera's speed: the planned camera's
// largest second difference over frames is at most 4 v / (sigma_f sqrt(2 pi)), v the
// rigid camera's largest step a frame and sigma_f sigma in frames. The same bound
// holds for one object's camera. Fails unless both are within it; prints each as a
// share of its bound, and the largest second difference in units of the group's size
// (over the camera's mean distance to its look-at: the reach through the lens's fixed
// factor), so that scales of 1e-3 and 1e5 read alike.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "checker.hpp"

namespace {

struct Camera {
  double location[3], look_at[3];
};

// The camera of every frame of a --poses table (its columns repeat on each object's
// row of a frame; the first row of a frame is taken), or exit 1 naming the file.
std::vector<Camera> read_cameras(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) {
    std::cerr << "group_smooth_check: cannot read " << path << "\n";
    std::exit(1);
  }
  const std::vector<std::string> header = keyframe::test::split_csv(line);
  const auto column = [&](const char* name) {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end()) {
      std::cerr << "group_smooth_check: " << path << " has no column " << name << "\n";
      std::exit(1);
    }
    return std::size_t(at - header.begin());
  };
  const std::size_t frame = column("frame"), camera = column("camera_x"),
                    look = column("look_at_x");
  std::vector<Camera> cameras;
  std::string last_frame;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = keyframe::test::split_csv(line);
    if (fields.size() != header.size()) {
      std::cerr << "group_smooth_check: " << path << ": a row of " << fields.size() << " fields\n";
      std::exit(1);
    }
    if (fields[frame] == last_frame) continue;
    last_frame = fields[frame];
    Camera c;
    for (int i = 0; i < 3; ++i) {
      c.location[i] = std::stod(fields[camera + i]);
      c.look_at[i] = std::stod(fields[look + i]);
    }
    cameras.push_back(c);
  }
  return cameras;
}

// The largest second difference of the camera's location over the frames, over the
// camera's mean distance to its look-at.
double second_difference(const std::vector<Camera>& cameras, double& largest) {
  double distance = 0;
  largest = 0;
  for (std::size_t f = 0; f < cameras.size(); ++f) {
    const Camera& c = cameras[f];
    distance += std::hypot(c.location[0] - c.look_at[0], c.location[1] - c.look_at[1],
                           c.location[2] - c.look_at[2]);
    if (f == 0 || f + 1 == cameras.size()) continue;
    double d[3];
    for (int i = 0; i < 3; ++i) {
      d[i] = cameras[f + 1].location[i] + cameras[f - 1].location[i] - 2 * c.location[i];
    }
    largest = std::max(largest, std::hypot(d[0], d[1], d[2]));
  }
  return largest / (distance / cameras.size());
}

// A planned camera's largest second difference as a share of its bound (above), and
// in units of its size.
struct Smoothness {
  double share = 0, units = 0;
};

Smoothness smoothness(const char* planned_path, const char* rigid_path, double sigma_frames) {
  const std::vector<Camera> planned = read_cameras(planned_path), rigid = read_cameras(rigid_path);
  if (planned.size() != rigid.size() || planned.size() < 3) {
    std::cerr << "group_smooth_check: " << planned.size() << " and " << rigid.size()
              << " frames: expected the same clip, of at least 3 frames\n";
    std::exit(1);
  }
  double step = 0;
  for (std::size_t f = 0; f + 1 < rigid.size(); ++f) {
    const Camera &a = rigid[f], &b = rigid[f + 1];
    step = std::max(step, std::hypot(b.location[0] - a.location[0], b.location[1] - a.location[1],
                                     b.location[2] - a.location[2]));
  }
  double largest = 0;
  Smoothness out;
  out.units = second_difference(planned, largest);
  out.share = largest / (4 * step / (sigma_frames * std::sqrt(2 * M_PI)));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{
      "group_smooth_check", "SIGMA_FRAMES GROUP.csv GROUP_RIGID.csv ONE.csv ONE_RIGID.csv"};
  checker.expect_arguments(argc, {5});
  const double sigma_frames = checker.number(argv[1], "SIGMA_FRAMES");
  const Smoothness group = smoothness(argv[2], argv[3], sigma_frames);
  const Smoothness one = smoothness(argv[4], argv[5], sigma_frames);
  const bool pass = group.share <= 1 && one.share <= 1;
  std::cout << "smoother: the group's camera's largest second difference is " << group.share
            << " of a smoothing's bound (" << group.units
            << " of its distance a frame squared), one object's on the zigzag " << one.share << " ("
            << one.units << ")" << (pass ? ": ok\n" : ": FAIL\n");
  return pass ? 0 : 1;
}
