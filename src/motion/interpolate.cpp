// Interpolation stage: a pose at (segment, u).
#include "keyframe/motion/interpolate.hpp"

#include <cmath>

namespace keyframe {

Interpolator::Interpolator(const Track& track, const InterpolationOptions& options)
    : track_(track),
      options_(options),
      translation_(track, options.translation, options.tangents),
      rotation_(track, options.rotation, options.spins, options.tangents) {
  if (options.speed == SpeedMode::constant) arc_length_.emplace(translation_);
}

}  // namespace keyframe
