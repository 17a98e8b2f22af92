kf_stage(load BELOW camera SOURCES planned_animation.cpp run_error.cpp)
