kf_stage(run BELOW output gltf SOURCES run_animation.cpp run_outputs.cpp output_paths.cpp progress.cpp)
