// Timing warnings: keys against the frame grid.
#include "keyframe/motion/timing_warnings.hpp"

#include <string>

#include "keyframe/base/number_format.hpp"
#include "keyframe/motion/sampler.hpp"

namespace keyframe {

void warn_about_close_keys(const RawKeyframes& raw, const Track& track, double fps,
                           Diagnostics& diagnostics) {
  const double frame = 1 / fps;
  for (std::size_t i = 1; i < track.size(); ++i) {
    const double gap = track.time(i) - track.time(i - 1);
    // A gap of one frame up to rounding is a whole frame, as in the frame count.
    if (gap * fps >= 1 - kFrameCountSlack) continue;
    diagnostics.warning(raw.keys[i].position_of(kTime),
                        "the key on line " + std::to_string(raw.keys[i].line) + " is " +
                            format_number(gap) + " s after the key on line " +
                            std::to_string(raw.keys[i - 1].line) + ", less than one frame (" +
                            format_number(frame) + " s at " + format_number(fps) +
                            " fps): one of their poses may never be shown");
  }
}

void warn_about_last_key(const RawKeyframes& raw, const Track& track, double fps,
                         Diagnostics& diagnostics) {
  if (track.size() < 2) return;
  const double steps = unlimited_frame_count(track.start_time(), track.end_time(), fps) - 1;
  const double last_frame = track.start_time() + steps / fps;
  const double short_by = track.end_time() - last_frame;
  if (!(short_by * fps > kFrameCountSlack)) return;
  diagnostics.warning(
      raw.keys.back().position_of(kTime),
      "the last key (t = " + format_number(track.end_time()) + " s) falls between two frames at " +
          format_number(fps) + " fps: the last frame is at " + format_number(last_frame) + " s, " +
          format_number(short_by) + " s before it, so the last pose is not shown exactly");
}

}  // namespace keyframe
