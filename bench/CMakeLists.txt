# `make bench`: Google Benchmark over the hot paths, each beside its baseline in the
# same run (docs/benchmarks.md). Eigen and GLM are here only to be measured against.
find_package(benchmark REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_path(GLM_INCLUDE_DIR glm/gtc/quaternion.hpp REQUIRED)

add_executable(keyframe_bench bench_pose.cpp bench_camera.cpp bench_parse.cpp bench_write.cpp)
target_link_libraries(keyframe_bench PRIVATE keyframe_core benchmark::benchmark_main Eigen3::Eigen)
target_include_directories(keyframe_bench SYSTEM PRIVATE ${GLM_INCLUDE_DIR})
target_compile_options(keyframe_bench PRIVATE -Wall -Wextra -Werror)
target_compile_definitions(keyframe_bench PRIVATE KEYFRAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Peak resident memory of a command (wait4's ru_maxrss), for the million-frame run.
add_executable(peak_rss peak_rss.cpp)
target_compile_options(peak_rss PRIVATE -Wall -Wextra -Werror)

# The viewer's frame rate and reload time (its private headers: it drives the renderer
# off-screen as --screenshot does).
if(TARGET keyframe_view)
  add_executable(view_bench view_bench.cpp)
  target_link_libraries(view_bench PRIVATE keyframe_view PkgConfig::KF_VIEW_LIBS)
  target_include_directories(view_bench PRIVATE ${PROJECT_SOURCE_DIR}/src/view)
  target_compile_options(view_bench PRIVATE -Wall -Wextra -Werror)
endif()
