kf_stage(base
  SOURCES math.cpp number_format.cpp diagnostics.cpp report.cpp input_file.cpp file_paths.cpp
          atomic_write.cpp created_paths.cpp)
