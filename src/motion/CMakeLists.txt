kf_stage(motion BELOW input
  SOURCES slerp.cpp translation_curve.cpp rotation_curve.cpp easing.cpp arc_length.cpp
          interpolate.cpp sampler.cpp timing_warnings.cpp subframe_offset.cpp)
