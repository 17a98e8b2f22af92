kf_stage(camera BELOW motion
  SOURCES framing.cpp path_smoothing.cpp camera_follow.cpp camera_chase.cpp camera_sky.cpp
          camera_path.cpp camera_target.cpp camera.cpp)
