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

# One static library a stage, each in its folder of src/ with its headers in
# include/keyframe/<stage>/ (docs/architecture.md). A stage links the stages below it,
# and sees only their headers and its own: kf_stage gives each library an include
# folder of its own, build/stage-include/<stage>/keyframe/, holding links to those
# stages' header folders and no others, so a lower stage that includes a higher one's
# header fails to compile ("No such file or directory").
set(KF_STAGE_INCLUDE ${PROJECT_BINARY_DIR}/stage-include)
# kf_stage(NAME [BELOW stage...] SOURCES file... [LINK library...])
function(kf_stage name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "BELOW;SOURCES;LINK")
  set(visible ${name})
  foreach(lower ${arg_BELOW})
    get_property(lower_visible GLOBAL PROPERTY KF_STAGE_VISIBLE_${lower})
    list(APPEND visible ${lower_visible})
  endforeach()
  list(REMOVE_DUPLICATES visible)
  set_property(GLOBAL PROPERTY KF_STAGE_VISIBLE_${name} ${visible})
  set(view ${KF_STAGE_INCLUDE}/${name}/keyframe)
  file(REMOVE_RECURSE ${view})
  file(MAKE_DIRECTORY ${view})
  foreach(stage ${visible})
    if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/include/keyframe/${stage})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/keyframe/${stage} ${view}/${stage} SYMBOLIC)
    endif()
  endforeach()
  # A header that no source of its stage includes first is compiled alone here, in the
  # stage's view: it must hold everything it needs, and only from its stage and below.
  set(header_checks)
  file(GLOB headers RELATIVE ${PROJECT_SOURCE_DIR}/include/keyframe/${name}
       ${PROJECT_SOURCE_DIR}/include/keyframe/${name}/*.hpp)
  foreach(header ${headers})
    get_filename_component(stem ${header} NAME_WE)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stem}.cpp)
      set(check ${PROJECT_BINARY_DIR}/header-checks/${name}/${stem}.cpp)
      file(CONFIGURE OUTPUT ${check} CONTENT "#include \"keyframe/${name}/${header}\"\n")
      list(APPEND header_checks ${check})
    endif()
  endforeach()
  add_library(keyframe_${name} STATIC ${arg_SOURCES} ${header_checks})
  target_include_directories(keyframe_${name} PUBLIC ${KF_STAGE_INCLUDE}/${name})
  target_compile_options(keyframe_${name} PRIVATE ${KEYFRAME_WARNINGS})
  foreach(lower ${arg_BELOW})
    target_link_libraries(keyframe_${name} PUBLIC keyframe_${lower})
  endforeach()
  if(arg_LINK)
    target_link_libraries(keyframe_${name} PRIVATE ${arg_LINK})
  endif()
endfunction()

add_subdirectory(src/base)
add_subdirectory(src/input)
add_subdirectory(src/motion)
add_subdirectory(src/camera)
add_subdirectory(src/load)
add_subdirectory(src/output)
add_subdirectory(src/gltf)
add_subdirectory(src/run)

include(CTest)

# The live viewer (`keyframe INFILE` with no OUTPREFIX; docs/viewer.md) is a stage of
# its own and a program of its own, keyframe-view, which keyframe starts: keyframe
# itself links no window library, so a batch run (a render node) needs none. Built
# where SDL2, libepoxy, Dear ImGui and libpng are found (make view installs them);
# the tests need it, so with BUILD_TESTING they must be found.
set(KEYFRAME_VIEWER AUTO CACHE STRING "Build the viewer keyframe-view: AUTO (where found), ON, OFF")
set(KF_BUILD_VIEWER OFF)
if(NOT KEYFRAME_VIEWER STREQUAL OFF)
  set(viewer_required)
  if(BUILD_TESTING OR KEYFRAME_VIEWER STREQUAL ON)
    set(viewer_required REQUIRED)
  endif()
  find_package(PkgConfig ${viewer_required})
  if(PkgConfig_FOUND)
    pkg_check_modules(KF_VIEW_LIBS ${viewer_required} IMPORTED_TARGET sdl2 epoxy imgui libpng wayland-client)
  endif()
  if(KF_VIEW_LIBS_FOUND)
    set(KF_BUILD_VIEWER ON)
    add_subdirectory(src/view)
  endif()
endif()
add_subdirectory(src/cli)

# Everything below the command line, for the tests, the benchmarks and the fuzzer.
add_library(keyframe_core INTERFACE)
target_link_libraries(keyframe_core INTERFACE keyframe_run)

install(TARGETS keyframe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET keyframe-view)
  install(TARGETS keyframe-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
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

if(BUILD_TESTING)
  add_subdirectory(tests)
else()
  # The folder configured with the tests before (make test, then make render): their
  # CTest files would go on listing test programs no longer built here, so ctest would
  # run stale ones. Without them it says there are no tests (make test builds them).
  file(REMOVE ${PROJECT_BINARY_DIR}/CTestTestfile.cmake ${PROJECT_BINARY_DIR}/tests/CTestTestfile.cmake)
endif()
