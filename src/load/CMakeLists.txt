kf_stage(load BELOW camera SOURCES planned_animation.cpp planned_objects.cpp run_error.cpp)
