// Tracks from keyframe text, for the unit tests of the stages above input/.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "keyframe/input/raw_keyframes.hpp"
#include "keyframe/input/track.hpp"
#include "test_support.hpp"

namespace keyframe::test {

// The track of a keyframe text that is known to be good (a test's own keys).
inline Track make_track(const std::string& text, TrackOptions options = {}) {
  Diagnostics diagnostics("test");
  auto track = build_track(parse_keyframes(text, diagnostics), options, diagnostics);
  EXPECT_TRUE(track.has_value()) << text;
  return *track;
}

// A track from keyframe text that must be valid.
inline Track track_from(const std::string& text) {
  Diagnostics diagnostics("test");
  std::optional<Track> track = build_track(parse_keyframes(text, diagnostics), {}, diagnostics);
  EXPECT_TRUE(track.has_value()) << text;
  return *track;
}

}  // namespace keyframe::test
