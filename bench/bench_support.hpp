// What the benchmarks share: the track they sample.
#pragma once

#include <random>
#include <string>

#include "keyframe/input/track.hpp"

namespace keyframe::bench {

// 100 keys a second apart: random positions in a 10-unit box, random rotations.
inline const Track& bench_track() {
  static const Track track = [] {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> coordinate(-5, 5), angle(-180, 180);
    std::string text;
    for (int i = 0; i < 100; ++i) {
      text += std::to_string(i);
      for (int k = 0; k < 6; ++k) text += ", " + std::to_string(coordinate(random));
      text += ", " + std::to_string(angle(random)) + "\n";
    }
    Diagnostics diagnostics("bench");
    return *build_track(parse_keyframes(text, diagnostics), {}, diagnostics);
  }();
  return track;
}

}  // namespace keyframe::bench
