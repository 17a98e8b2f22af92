kf_stage(input BELOW base SOURCES raw_keyframes.cpp track_builder.cpp ease_table.cpp ease_spec.cpp camera_keys.cpp)
