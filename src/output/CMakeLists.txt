kf_stage(output BELOW load SOURCES scene_writer.cpp trail_writer.cpp pose_table.cpp frame_files.cpp frame_manifest.cpp)
