kf_stage(base SOURCES math.cpp number_format.cpp diagnostics.cpp report.cpp file_io.cpp)
