// poses_check POSES.csv KEYS.csv DIR PREFIX
//
// Checks keyframe's pose and key tables against the frames DIR/PREFIX<digits>.pov, as
// an outside reader: every value is parsed back from the text, nothing is computed
// with keyframe's code.
//   - POSES.csv has the documented header and one row a frame, in order; its time,
//     position, orientation, camera location, look_at and angle equal the frame's
//     KF_Time, KF_Position, KF_Orientation, KF_Camera_Location, KF_Camera_Look_At and
//     KF_Camera_Angle (1e-9);
//   - speed and angular_speed agree with finite differences of the rows' positions and
//     orientations: central ones (kRateTolerance) on at least 9 frames in 10, and
//     one-sided ones (kOneSidedTolerance) next to a corner of the motion. Run it at a
//     high frame rate: the differences' own error falls with 1 / fps;
//   - KEYS.csv has its header, and each key's frame is the one nearest its time.
// Prints what it measured; exit 1 on the first failure.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "checker.hpp"
#include "scene_text.hpp"

namespace {

constexpr double kValueTolerance = 1e-9;  // table and scene: the same text, parsed twice
// Rates, as shares of the clip's largest: a central difference is good to about
// (1 / fps)^2 of the curvature, a one-sided one to (1 / fps).
constexpr double kRateTolerance = 1e-3;
constexpr double kOneSidedTolerance = 1e-2;

bool read_table(const std::string& path, keyframe::test::CsvTable& table) {
  std::string error;
  if (keyframe::test::read_csv_table(path, table, error)) return true;
  std::cerr << "poses_check: " << error << "\n";
  return false;
}

// Angle (radians) of the rotation between unit quaternions, for q and -q alike: from
// the vector part of conj(a) b, which keeps small angles exact.
double turn_between(const double* a, const double* b) {
  const double vx = a[0] * b[1] - a[1] * b[0] - a[2] * b[3] + a[3] * b[2];
  const double vy = a[0] * b[2] + a[1] * b[3] - a[2] * b[0] - a[3] * b[1];
  const double vz = a[0] * b[3] - a[1] * b[2] + a[2] * b[1] - a[3] * b[0];
  const double w = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  return 2 * std::atan2(std::sqrt(vx * vx + vy * vy + vz * vz), std::fabs(w));
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{"poses_check", "POSES.csv KEYS.csv DIR PREFIX"};
  checker.expect_arguments(argc, {4});
  const std::string expected_header =
      "frame,time,x,y,z,qw,qx,qy,qz,camera_x,camera_y,camera_z,look_at_x,look_at_y,look_at_z,"
      "angle,speed,angular_speed";
  keyframe::test::CsvTable poses, keys;
  if (!read_table(argv[1], poses) || !read_table(argv[2], keys)) return 1;
  std::string header;
  for (const std::string& h : poses.header) header += (header.empty() ? "" : ",") + h;
  if (header != expected_header) {
    std::cerr << "poses_check: header is '" << header << "'\n";
    return 1;
  }
  std::string key_header;
  for (const std::string& h : keys.header) key_header += (key_header.empty() ? "" : ",") + h;
  if (key_header != "key,time,frame,x,y,z,qw,qx,qy,qz") {
    std::cerr << "poses_check: key table header is '" << key_header << "'\n";
    return 1;
  }

  const std::vector<std::filesystem::path> frames = keyframe::test::frame_files(argv[3], argv[4]);
  if (frames.size() != poses.rows.size() || frames.size() < 3) {
    std::cerr << "poses_check: " << poses.rows.size() << " rows for " << frames.size()
              << " frames\n";
    return 1;
  }

  // Columns of a row, by the header's order.
  enum { kFrame, kTime, kX, kQw = 5, kCamera = 9, kLookAt = 12, kAngle = 15, kSpeed, kTurn };
  double largest_difference = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::vector<double>& row = poses.rows[i];
    const auto declared = keyframe::test::read_declarations(frames[i].string());
    const auto compare = [&](const char* name, int column, std::size_t n) {
      const auto found = declared.find(name);
      if (found == declared.end() || found->second.size() != n) {
        std::cerr << "poses_check: " << frames[i] << ": no " << name << "\n";
        return false;
      }
      for (std::size_t k = 0; k < n; ++k) {
        const double d = std::fabs(found->second[k] - row[column + k]);
        largest_difference = std::max(largest_difference, d);
        if (!(d <= kValueTolerance)) {
          std::cerr << "poses_check: row " << i << ": column " << poses.header[column + k] << " is "
                    << row[column + k] << ", but " << frames[i].filename().string() << " declares "
                    << name << " " << found->second[k] << "\n";
          return false;
        }
      }
      return true;
    };
    if (row[kFrame] != static_cast<double>(i)) {
      std::cerr << "poses_check: row " << i << " is frame " << row[kFrame] << "\n";
      return 1;
    }
    if (!compare("KF_Time", kTime, 1) || !compare("KF_Position", kX, 3) ||
        !compare("KF_Orientation", kQw, 4) || !compare("KF_Camera_Location", kCamera, 3) ||
        !compare("KF_Camera_Look_At", kLookAt, 3) || !compare("KF_Camera_Angle", kAngle, 1)) {
      return 1;
    }
  }

  // Key frames: the nearest to each key's time.
  const double t0 = poses.rows.front()[kTime];
  const double step = poses.rows[1][kTime] - t0;
  for (const std::vector<double>& key : keys.rows) {
    const double nearest =
        std::min(std::round((key[1] - t0) / step), static_cast<double>(frames.size() - 1));
    if (key[2] != nearest) {
      std::cerr << "poses_check: key " << key[0] << " at " << key[1] << " s has frame " << key[2]
                << ", the nearest is " << nearest << "\n";
      return 1;
    }
  }

  double top_speed = 0, top_turn = 0;
  for (const std::vector<double>& row : poses.rows) {
    top_speed = std::max(top_speed, row[kSpeed]);
    top_turn = std::max(top_turn, row[kTurn]);
  }
  // The differences of rows a and b against frame i's rates, as shares of the largest.
  struct Misfit {
    double speed, turn;
  };
  const auto misfit = [&](std::size_t i, std::size_t a, std::size_t b) {
    const std::vector<double>&ra = poses.rows[a], &rb = poses.rows[b];
    const double dt = rb[kTime] - ra[kTime];
    const double dx = rb[kX] - ra[kX], dy = rb[kX + 1] - ra[kX + 1], dz = rb[kX + 2] - ra[kX + 2];
    const double speed = std::sqrt(dx * dx + dy * dy + dz * dz) / dt;
    const double turn = turn_between(&ra[kQw], &rb[kQw]) / dt * 180 / M_PI;
    return Misfit{top_speed > 0 ? std::fabs(speed - poses.rows[i][kSpeed]) / top_speed : 0,
                  top_turn > 0 ? std::fabs(turn - poses.rows[i][kTurn]) / top_turn : 0};
  };
  const auto fits = [](Misfit m, double tolerance) {
    return m.speed <= tolerance && m.turn <= tolerance;
  };
  // A frame's rates are the central difference's; where a corner of the motion lies
  // within a frame of it (a key of a linear path, a key crossed at constant speed or
  // under a whole-clip ease, a change of segment duration), the central difference
  // straddles it and the rates are instead those of one side: the backward or the
  // forward difference, which is good only to (1 / fps) of the curvature. Most frames
  // must fit the central difference.
  double worst = 0;
  std::size_t central = 0;
  const std::size_t last = frames.size() - 1;
  for (std::size_t i = 0; i <= last; ++i) {
    const Misfit backward = misfit(i, i > 0 ? i - 1 : 0, i > 0 ? i : 1);
    const Misfit forward = misfit(i, i < last ? i : last - 1, i < last ? i + 1 : last);
    if (i > 0 && i < last) {
      const Misfit m = misfit(i, i - 1, i + 1);
      if (fits(m, kRateTolerance)) {
        worst = std::max({worst, m.speed, m.turn});
        ++central;
        continue;
      }
    }
    if (fits(backward, kOneSidedTolerance) || fits(forward, kOneSidedTolerance)) continue;
    std::cerr << "poses_check: frame " << i << ": speed " << poses.rows[i][kSpeed]
              << " and angular speed " << poses.rows[i][kTurn]
              << " fit no difference of the rows: backward off by " << backward.speed << " and "
              << backward.turn << ", forward by " << forward.speed << " and " << forward.turn
              << " of the largest rates\n";
    return 1;
  }
  if (central < frames.size() * 9 / 10) {
    std::cerr << "poses_check: only " << central << " of " << frames.size()
              << " frames fit the central difference\n";
    return 1;
  }
  std::cout << "poses_check: " << poses.rows.size() << " rows match the scenes (largest difference "
            << largest_difference << "), " << keys.rows.size()
            << " keys at their nearest frames; speed and angular speed within " << worst
            << " of the largest rates from central differences at " << central << " of "
            << frames.size() << " frames, the rest within " << kOneSidedTolerance
            << " from one side\n";
  return 0;
}
