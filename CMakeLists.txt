cmake_minimum_required(VERSION 3.18)
project(keyframe VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# `make sanitize`: everything, tests included, under AddressSanitizer and
# UndefinedBehaviorSanitizer (with the float checks 'undefined' leaves out); the
# first report stops the program.
option(KEYFRAME_SANITIZE "Build with ASan and UBSan" OFF)
if(KEYFRAME_SANITIZE)
  set(KEYFRAME_SANITIZERS -fsanitize=address,undefined,float-divide-by-zero,float-cast-overflow
                          -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # GCC 12 warns of uninitialised members inside <regex> and <functional> once
  # sanitizer instrumentation changes its inlining (false positives, GCC bug 105562).
  add_compile_options(${KEYFRAME_SANITIZERS} -Wno-maybe-uninitialized)
  add_link_options(${KEYFRAME_SANITIZERS})
endif()

# `make fuzz`: the libFuzzer target over parsing, validation and what follows
# (tests/fuzz/), with ASan and UBSan; clang only.
option(KEYFRAME_FUZZ "Build the libFuzzer target keyframe_fuzz (clang)" OFF)
if(KEYFRAME_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
endif()

include(GNUInstallDirs)
find_package(CLI11 REQUIRED)
# glTF export (Debian's libtinygltf-dev: a shared library with its implementation).
find_package(TinyGLTF REQUIRED)

# Warnings are errors on our own code only (not on CLI11's or GoogleTest's headers).
set(KEYFRAME_WARNINGS -Wall -Wextra -Werror -Wshadow -Wconversion -Wno-sign-conversion)

add_library(keyframe_core STATIC
  src/number_format.cpp
  src/diagnostics.cpp
  src/parse.cpp
  src/validate.cpp
  src/quaternion.cpp
  src/slerp.cpp
  src/interpolate.cpp
  src/translation_curve.cpp
  src/rotation_curve.cpp
  src/easing.cpp
  src/arc_length.cpp
  src/sampler.cpp
  src/framing.cpp
  src/path_smoothing.cpp
  src/camera_follow.cpp
  src/camera_chase.cpp
  src/camera_sky.cpp
  src/camera_path.cpp
  src/camera.cpp
  src/pose_table.cpp
  src/scene_writer.cpp
  src/trail_writer.cpp
  src/glider_mesh.cpp
  src/gltf_animation.cpp
  src/gltf_mesh_input.cpp
  src/gltf_writer.cpp
  src/output_files.cpp
  src/frame_manifest.cpp
  src/timing_warnings.cpp
  src/progress.cpp
  src/report.cpp
  src/animation.cpp)
target_include_directories(keyframe_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_options(keyframe_core PRIVATE ${KEYFRAME_WARNINGS})
target_link_libraries(keyframe_core PRIVATE TinyGLTF::TinyGLTF)

add_executable(keyframe src/main.cpp)
target_link_libraries(keyframe PRIVATE keyframe_core CLI11::CLI11)
target_compile_options(keyframe PRIVATE ${KEYFRAME_WARNINGS})
target_compile_definitions(keyframe PRIVATE
  KEYFRAME_VERSION="${PROJECT_VERSION}"
  KEYFRAME_SOURCE_TEMPLATE_DIR="${PROJECT_SOURCE_DIR}/templates")

install(TARGETS keyframe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/keyframe/templates)

if(KEYFRAME_FUZZ)
  add_executable(keyframe_fuzz tests/fuzz/fuzz_keyframes.cpp)
  target_link_libraries(keyframe_fuzz PRIVATE keyframe_core)
  target_link_options(keyframe_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endif()

option(KEYFRAME_BENCH "Build the benchmarks in bench/ (make bench)" OFF)
if(KEYFRAME_BENCH)
  add_subdirectory(bench)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
else()
  # The folder configured with the tests before (make test, then make render): their
  # CTest files would go on listing test programs no longer built here, so ctest would
  # run stale ones. Without them it says there are no tests (make test builds them).
  file(REMOVE ${PROJECT_BINARY_DIR}/CTestTestfile.cmake ${PROJECT_BINARY_DIR}/tests/CTestTestfile.cmake)
endif()
