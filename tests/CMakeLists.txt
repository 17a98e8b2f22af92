find_package(GTest REQUIRED)
include(GoogleTest)

set(KF_TEST_WARNINGS -Wall -Wextra -Werror)
set(KF_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(KF_TOOLS ${CMAKE_CURRENT_SOURCE_DIR}/tools)

# Unit tests, one file per source stage.
add_executable(keyframe_unit_tests
  unit/test_quaternion.cpp
  unit/test_interpolate.cpp
  unit/test_sampler.cpp
  unit/test_motion_blur.cpp
  unit/test_parse.cpp
  unit/test_pose_table.cpp
  unit/test_validate.cpp
  unit/test_framing.cpp
  unit/test_path_smoothing.cpp
  unit/test_camera_follow.cpp
  unit/test_camera_chase.cpp
  unit/test_camera_sky.cpp
  unit/test_camera_path.cpp
  unit/test_camera.cpp
  unit/test_number_format.cpp
  unit/test_scene_writer.cpp
  unit/test_trail_writer.cpp
  unit/test_output_files.cpp
  unit/test_translation_curve.cpp
  unit/test_rotation_curve.cpp
  unit/test_easing.cpp
  unit/test_arc_length.cpp
  unit/test_glider_mesh.cpp
  unit/test_gltf_animation.cpp
  unit/test_gltf_writer.cpp
  unit/test_hardening.cpp)
target_link_libraries(keyframe_unit_tests PRIVATE keyframe_core GTest::gtest_main TinyGLTF::TinyGLTF)
target_compile_definitions(keyframe_unit_tests PRIVATE KEYFRAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# GLM (libglm-dev, header-only) is an independent implementation to test against.
find_path(GLM_INCLUDE_DIR glm/gtx/spline.hpp REQUIRED)
target_include_directories(keyframe_unit_tests SYSTEM PRIVATE ${GLM_INCLUDE_DIR})
target_compile_options(keyframe_unit_tests PRIVATE ${KF_TEST_WARNINGS})
gtest_discover_tests(keyframe_unit_tests PROPERTIES LABELS unit)

# CTest ignores a test's exit status once PASS_REGULAR_EXPRESSION is set: a run that
# prints the right line and then fails (a sanitizer's leak report at exit) would pass.
# So every test with a pass regex runs under tests/tools/expect-status or expect-exit,
# which print "test failed: ..." on a wrong status, and fails on that line. The check
# at the end of this file stops the configuration if a pass regex is set any other way.
set(KF_FAILED_MARK "(^|\n)test failed: ")
# kf_add_test(NAME STATUS REGEX [SKIPPABLE] [LABELS L...] COMMAND ARGS...): COMMAND
# exits with STATUS and prints something matching REGEX. SKIPPABLE: exit status 77
# means it could not run here (tools/run-tests decides whether that fails the run).
function(kf_add_test name status regex)
  cmake_parse_arguments(PARSE_ARGV 3 arg "SKIPPABLE" "" "LABELS;COMMAND")
  set(skip)
  if(arg_SKIPPABLE)
    set(skip --skippable)
  endif()
  add_test(NAME ${name} COMMAND ${KF_TOOLS}/expect-status ${skip} ${status} ${arg_COMMAND})
  set_property(GLOBAL APPEND PROPERTY KF_STATUS_CHECKED_TESTS ${name})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}"
                       FAIL_REGULAR_EXPRESSION "${KF_FAILED_MARK}" LABELS "${arg_LABELS}")
  if(arg_SKIPPABLE)
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endfunction()

# The fuzz entry point over every input that ever crashed it, and over its seeds.
add_executable(fuzz_replay fuzz/fuzz_keyframes.cpp fuzz/replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE keyframe_core)
target_compile_options(fuzz_replay PRIVATE ${KF_TEST_WARNINGS})
kf_add_test(fuzz.regressions 0 "[1-9][0-9]* inputs replayed" LABELS unit
            COMMAND $<TARGET_FILE:fuzz_replay> ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-regressions
                    ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR}/bad ${CMAKE_CURRENT_SOURCE_DIR}/cli)

foreach(tool golden_compare mask_check framing_check scenery_check camera_check colour_check png_pixels
             trail_check poses_check gltf_check blur_check frame_times_check)
  add_executable(${tool} tools/${tool}.cpp)
  target_compile_options(${tool} PRIVATE ${KF_TEST_WARNINGS})
endforeach()
# gltf_check reads the asset back with tinygltf (libtinygltf-dev, which holds the
# implementation: no TINYGLTF_IMPLEMENTATION here) and its JSON with nlohmann-json.
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
target_link_libraries(gltf_check PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)

# A regex here must not contain ';': CMake would split it into a list of regexes,
# any one of which passes the test.
# kf_expect(TEST LABEL STATUS REGEX ARGS...): keyframe ARGS exits with STATUS, prints
# something matching REGEX, and (when STATUS is not 0) writes nothing to
# ${KF_WORK}/TEST. ARGS may use @OUT@ for that directory.
function(kf_expect test label status regex)
  string(REPLACE "@OUT@" "${KF_WORK}/${test}" args "${ARGN}")
  add_test(NAME ${test}
           COMMAND ${KF_TOOLS}/expect-exit ${status} ${KF_WORK}/${test} $<TARGET_FILE:keyframe> ${args})
  set_property(GLOBAL APPEND PROPERTY KF_STATUS_CHECKED_TESTS ${test})
  set_tests_properties(${test} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}"
                       FAIL_REGULAR_EXPRESSION "${KF_FAILED_MARK}" LABELS ${label})
endfunction()
function(kf_cli_test name status regex)
  kf_expect(cli.${name} cli ${status} "${regex}" ${ARGN})
endfunction()
# Bad input (tests/bad/): status 1 (2 for usage errors), the message, nothing written.
function(kf_bad_test name status regex)
  kf_expect(bad.${name} cli ${status} "${regex}" ${ARGN})
endfunction()

set(KF_EXAMPLE ${PROJECT_SOURCE_DIR}/examples/fly-by.key)
set(KF_CAMERA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/camera)

kf_cli_test(help 0 "Usage: keyframe \\[OPTIONS\\] INFILE \\[OUTPREFIX\\]" --help)
kf_cli_test(version 0 "^keyframe ${PROJECT_VERSION}\n" --version)
kf_cli_test(max-frames-raised 0 "keyframe: 13 frames, 4 s at 3 fps"
            --fps 3 --max-frames 13 ${KF_EXAMPLE} @OUT@/a_)
kf_cli_test(summary 0
            "^keyframe: 121 frames, 4 s at 30 fps: [^ ]*/a_0000.pov \\.\\. [^ ]*/a_0120.pov \\(121 written, 0 unchanged\\)\n$"
            ${KF_EXAMPLE} @OUT@/a_)
kf_cli_test(still 0 "keyframe: 1 frame, 0 s at 30 fps: [^ ]*/a_0000.pov \\(1 written"
            ${PROJECT_SOURCE_DIR}/examples/still.key @OUT@/a_)

# Smooth motion options.
kf_cli_test(spins-warning 0
            "spin.key:7:31: warning: the keys on lines 6 and 7 are 720 degrees apart about the same axis. the shorter way \\(0 degrees\\) is taken. Use --spins to turn as written\n[^\n]*spin.key:8:31: warning: the keys on lines 7 and 8 are 270 degrees apart[^\n]*\nkeyframe: 91 frames"
            ${PROJECT_SOURCE_DIR}/examples/spin.key @OUT@/a_)
kf_cli_test(spins-quiet 0 "^keyframe: 91 frames"
            --spins ${PROJECT_SOURCE_DIR}/examples/spin.key @OUT@/a_)

# --check, --quiet, --werror, and a warning.
kf_cli_test(check-good 0 "^keyframe: [^ ]*fly-by.key: 4 keys, 121 frames at 30 fps. nothing written \\(--check\\)\n$"
            --check ${KF_EXAMPLE})
kf_cli_test(check-bad 1 "too-few-fields.key:1:20: error: too few fields"
            --check ${CMAKE_CURRENT_SOURCE_DIR}/bad/too-few-fields.key @OUT@/a_)
# --check plans the camera too: a keyed camera that comes into the object is found.
kf_cli_test(check-camera-path 1 "error: --camera path:[^ ]*comes-too-close.txt: the camera comes too close to the object at t = 0.8 s"
            --check --camera path:${CMAKE_CURRENT_SOURCE_DIR}/bad/camera/comes-too-close.txt ${KF_EXAMPLE})
kf_cli_test(check-camera-path-good 0 "4 keys, 121 frames at 30 fps. nothing written"
            --check --camera path:${KF_CAMERA_DIR}/over-the-top.txt ${KF_EXAMPLE})
# The camera file's name is taken as written, whatever the case of "path:".
configure_file(${KF_CAMERA_DIR}/over-the-top.txt ${CMAKE_CURRENT_BINARY_DIR}/generated/Over-The-Top.TXT COPYONLY)
kf_cli_test(camera-path-mixed-case 0 "^keyframe: 121 frames"
            --camera PATH:${CMAKE_CURRENT_BINARY_DIR}/generated/Over-The-Top.TXT ${KF_EXAMPLE} @OUT@/a_)
kf_cli_test(check-writes-nothing 0 "nothing written"
            --check ${KF_EXAMPLE} @OUT@/a_)
set_tests_properties(cli.check-writes-nothing PROPERTIES FIXTURES_SETUP check-writes-nothing)
add_test(NAME cli.check-writes-nothing-verify COMMAND test ! -e ${KF_WORK}/check-writes-nothing)
set_tests_properties(cli.check-writes-nothing-verify PROPERTIES
  FIXTURES_REQUIRED check-writes-nothing LABELS cli)
kf_cli_test(close-keys-warning 0
            "close-keys.key:3:1: warning: the key on line 3 is 0.01 s after the key on line 2, less than one frame \\(0.0333333333 s at 30 fps\\): one of their poses may never be shown\nkeyframe: 31 frames"
            ${CMAKE_CURRENT_SOURCE_DIR}/cli/close-keys.key @OUT@/a_)
kf_cli_test(last-key-warning 0
            "last-key-between-frames.key:3:1: warning: the last key \\(t = 2.51 s\\) falls between two frames at 30 fps: the last frame is at 2.5 s, 0.01 s before it, so the last pose is not shown exactly\nkeyframe: 76 frames"
            ${CMAKE_CURRENT_SOURCE_DIR}/cli/last-key-between-frames.key @OUT@/a_)
# The frame count's slack, end to end: keys 0.0005 of a frame short of a whole frame
# lose the last frame (and say so), keys 1e-12 of a frame short keep it.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/just-short.key "0, 0,0,0, 0,1,0, 0\n0.9995, 1,0,0, 0,1,0, 0\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/rounding-short.key "0, 0,0,0, 0,1,0, 0\n0.999999999999, 1,0,0, 0,1,0, 0\n")
kf_cli_test(frame-count-just-short 0
            "just-short.key:2:1: warning: the last key \\(t = 0.9995 s\\) falls between two frames at 1 fps: the last frame is at 0 s[^\n]*\nkeyframe: 1 frame, 0.9995 s at 1 fps: [^ ]*/a_0000.pov \\(1 written"
            --fps 1 ${CMAKE_CURRENT_BINARY_DIR}/generated/just-short.key @OUT@/a_)
kf_cli_test(frame-count-rounding-short 0
            "^keyframe: 2 frames, 1 s at 1 fps: [^ ]*/a_0000.pov .. [^ ]*/a_0001.pov \\(2 written"
            --fps 1 ${CMAKE_CURRENT_BINARY_DIR}/generated/rounding-short.key @OUT@/a_)
kf_cli_test(last-key-exact 0 "^keyframe: 252 frames"
            --fps 100 ${CMAKE_CURRENT_SOURCE_DIR}/cli/last-key-between-frames.key @OUT@/a_)
kf_cli_test(quiet 0 "^keyframe: 31 frames"
            --quiet ${CMAKE_CURRENT_SOURCE_DIR}/cli/close-keys.key @OUT@/a_)
kf_cli_test(werror 1 "close-keys.key:3:1: error: the key on line 3 is 0.01 s after [^\n]* \\[--werror\\]"
            --werror ${CMAKE_CURRENT_SOURCE_DIR}/cli/close-keys.key @OUT@/a_)

# Standard input, and a rerun over unchanged output (which rewrites nothing).
kf_add_test(cli.stdin 0 "^keyframe: 121 frames" LABELS cli COMMAND
            ${KF_TOOLS}/expect-exit --stdin ${KF_EXAMPLE} 0 ${KF_WORK}/stdin $<TARGET_FILE:keyframe> - ${KF_WORK}/stdin/a_)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/three-fields.txt "0, 1, 2\n")
kf_add_test(cli.stdin-error 0 "<stdin>:1:8: error: too few fields" LABELS cli COMMAND
            ${KF_TOOLS}/expect-exit --stdin ${CMAKE_CURRENT_BINARY_DIR}/generated/three-fields.txt 1
            ${KF_WORK}/stdin-error $<TARGET_FILE:keyframe> - ${KF_WORK}/stdin-error/a_)
kf_add_test(cli.rerun-unchanged 0 "\\(0 written, 121 unchanged\\)" LABELS cli COMMAND bash -c
            "rm -rf '${KF_WORK}/rerun' && '$<TARGET_FILE:keyframe>' '${KF_EXAMPLE}' '${KF_WORK}/rerun/a_' 2>/dev/null && '$<TARGET_FILE:keyframe>' '${KF_EXAMPLE}' '${KF_WORK}/rerun/a_'")

# --camera fixed looks at the path's centre in every frame, whatever the case of its value.
kf_add_test(cli.camera-fixed 0
            "KF_Camera_Look_At = <0, 0.6, 0.75>.\n#declare KF_Path_Center = <0, 0.6, 0.75>.\n#declare KF_Camera_Look_At = <0, 0.6, 0.75>."
            LABELS cli COMMAND bash -c
            "rm -rf '${KF_WORK}/camera-fixed' && '$<TARGET_FILE:keyframe>' --camera Fixed '${KF_EXAMPLE}' '${KF_WORK}/camera-fixed/a_' 2>/dev/null && grep -h -e '^#declare KF_Camera_Look_At' -e '^#declare KF_Path_Center' '${KF_WORK}/camera-fixed/a_0000.pov' '${KF_WORK}/camera-fixed/a_0120.pov'")

# A shorter run over a longer one's frames leaves exactly its own.
kf_add_test(cli.stale-frames 0
            "\\(21 written, 0 unchanged, 21 stale frame files removed\\)\na_0000.pov [^\n]*a_0020.pov default.inc keep.txt"
            LABELS cli COMMAND bash -c
            "set -o pipefail && rm -rf '${KF_WORK}/stale' && '$<TARGET_FILE:keyframe>' --fps 10 '${KF_EXAMPLE}' '${KF_WORK}/stale/a_' 2>/dev/null && touch '${KF_WORK}/stale/a_0040.png' '${KF_WORK}/stale/keep.txt' && '$<TARGET_FILE:keyframe>' --fps 5 '${KF_EXAMPLE}' '${KF_WORK}/stale/a_' && ls '${KF_WORK}/stale' | tr '\\n' ' '")

# --trail: one include beside the frames, included by each frame and changing nothing
# else in it; a run without --trail removes it.
kf_add_test(cli.trail-files 0 "trail-files: one include, 14 points and 4 keys, included by all 13 frames"
            LABELS cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/trail-files $<TARGET_FILE:keyframe>
                               ${KF_EXAMPLE} ${KF_WORK}/trail-files)
kf_bad_test(trail-quote 1 "keyframe: error: trail file name 'a\"_trail.inc' must not contain"
            --trail ${KF_EXAMPLE} @OUT@/a\"_)

# --motion-blur: the sub-frame scenes, their times, poses and cameras; no blur at N = 1;
# tables and glTF at the frames' times; reruns and stale sub-frames.
kf_add_test(cli.motion-blur-files 0 "motion-blur-files: 164 sub-frame times, 41 frames. N = 1 is no blur"
            LABELS cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/motion-blur-files $<TARGET_FILE:keyframe>
                               ${KF_EXAMPLE} ${KF_WORK}/motion-blur-files)
# make takes the blur as MOTION_BLUR=N, so that make preview can leave it out.
kf_add_test(cli.make-blur-in-kflags 2 "give the motion blur as MOTION_BLUR=N SHUTTER=S rather than in KFLAGS"
            LABELS cli COMMAND make -C ${PROJECT_SOURCE_DIR} -n scenes BUILD=${CMAKE_BINARY_DIR} KFLAGS=--motion-blur=4)
# An overshooting whole-clip ease on a 0.056 s clip, framed close, blurred: between its
# two frames the object strays from the smoothed path the frame camera follows (found by
# make fuzz). Every scene, frames and sub-frames, keeps the camera outside the object,
# aimed and framed as asked (camera_check --subframes).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/short-overshoot.key
     "1.1    -3, 0.6, 12,  0, 0, 1,  20\n1.156   2, 0.1,  0,  0, 1, 0, -20\n")
kf_add_test(cli.camera-clear-at-subframes 0 "aim: [^\n]*: ok\nframing: every frame within [^\n]* of 0.95: ok\n8 scenes checked\n"
            LABELS cli camera COMMAND bash -c
            "rm -rf \"$2\" && \"$0\" --ease-scope whole --ease 'cubic-bezier(0.3,-0.4,0.6,1.4)' --framing 0.95 --motion-blur 3 \"$1\" \"$2\"/f_ 2>/dev/null && \"$3\" \"$2\" f_ --subframes aim framing 0.95"
            $<TARGET_FILE:keyframe> ${CMAKE_CURRENT_BINARY_DIR}/generated/short-overshoot.key
            ${KF_WORK}/camera-clear-at-subframes $<TARGET_FILE:camera_check>)
kf_cli_test(check-motion-blur 0 "4 keys, 121 frames at 30 fps, 8 sub-frames each \\(--motion-blur\\). nothing written"
            --check --motion-blur 8 ${KF_EXAMPLE})

# Frame i at t_0 + i / fps over a long clip at 30 and 29.97 fps, sub-frames too: every
# scene's time and position against the exact ones (tests/cli/frame-times).
kf_add_test(cli.frame-times 0 "frame_times_check: 3001 frames at 30/1 fps, 3001 scenes[^\n]*\nframe_times_check: 2998 frames at 2997/100 fps, 8994 scenes"
            LABELS cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/frame-times $<TARGET_FILE:keyframe>
                               $<TARGET_FILE:frame_times_check> ${CMAKE_CURRENT_SOURCE_DIR}/cli/long-clip.key
                               ${KF_WORK}/frame-times)

# SIGKILL at many moments of a large run leaves only whole frames; a rerun repairs the set.
kf_add_test(cli.kill 0 "[0-9]+ kills, [1-9][0-9]* while frames were being written, 0 failures"
            LABELS cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill-test $<TARGET_FILE:keyframe>
                               ${KF_EXAMPLE} ${KF_WORK}/kill)
set_tests_properties(cli.kill PROPERTIES COST 100)  # the longest test: start it first

# A full disk, a read-only filesystem and a failing close(): caught, and no half file.
add_library(fail_io MODULE tools/fail_io.cpp)
target_link_libraries(fail_io PRIVATE ${CMAKE_DL_LIBS})
kf_add_test(cli.write-errors 0 "write errors caught" LABELS cli
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/write-errors $<TARGET_FILE:keyframe>
                    $<TARGET_FILE:fail_io> ${KF_EXAMPLE} ${KF_WORK}/write-errors)

# A progress line on a terminal (script(1) gives the run one), none when standard
# error is a pipe or file.
# (script -e exits with the run's status.)
kf_add_test(cli.progress-terminal 0
            "\rkeyframe: writing frame [0-9]+ of 40001 \\([0-9]+%\\)[^\n]*keyframe: 40001 frames"
            LABELS cli COMMAND bash -c
            "rm -rf '${KF_WORK}/progress-tty' && script -qec \"'$<TARGET_FILE:keyframe>' --fps 10000 '${KF_EXAMPLE}' '${KF_WORK}/progress-tty/a_'\" /dev/null")
# Through a pipe the whole output is the closing line: no progress, and no error.
kf_add_test(cli.progress-pipe 0 "^keyframe: 40001 frames, [^\n]*\n$" LABELS cli COMMAND bash -c
            "set -o pipefail && rm -rf '${KF_WORK}/progress-pipe' && '$<TARGET_FILE:keyframe>' --fps 10000 '${KF_EXAMPLE}' '${KF_WORK}/progress-pipe/a_' 2>&1 | cat")

# The installed binary finds the installed template.
kf_add_test(cli.install 0 "--template FILE=[^\n]*/work/install/share/keyframe/templates/default.inc"
            LABELS cli COMMAND bash -c
            "rm -rf '${KF_WORK}/install' && cmake --install '${CMAKE_BINARY_DIR}' --prefix '${KF_WORK}/install' >/dev/null && '${KF_WORK}/install/bin/keyframe' --help && test -f '${KF_WORK}/install/share/keyframe/templates/default.inc'")

# Every bad input in bad/: NAME.key gives the message in NAME.expect, status 1, no output.
file(GLOB KF_BAD_INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/bad/*.key)
foreach(bad ${KF_BAD_INPUTS})
  get_filename_component(name ${bad} NAME_WE)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/bad/${name}.expect expected)
  # An edited .expect file reconfigures, so the test never runs an old regex.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad/${name}.expect)
  string(STRIP "${expected}" expected)
  kf_bad_test(${name} 1 "${expected}" ${bad} @OUT@/a_)
endforeach()
# Every bad camera path in bad/camera/: NAME.txt with --camera path:NAME.txt gives the
# message in NAME.expect, status 1, no output.
file(GLOB KF_BAD_CAMERA_PATHS ${CMAKE_CURRENT_SOURCE_DIR}/bad/camera/*.txt)
foreach(bad ${KF_BAD_CAMERA_PATHS})
  get_filename_component(name ${bad} NAME_WE)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/bad/camera/${name}.expect expected)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad/camera/${name}.expect)
  string(STRIP "${expected}" expected)
  kf_bad_test(camera-path-${name} 1 "${expected}" --camera path:${bad} ${KF_EXAMPLE} @OUT@/a_)
endforeach()
include(bad/options.cmake)

# Bad inputs too big or too odd to keep in the repository, made at configure time.
set(KF_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
string(REPEAT "x" 1048576 kf_megabyte)
file(WRITE ${KF_GENERATED}/long-line.key "0, 0,0,0, 0,1,0, 0\n1, 1,0,0, 0,1,0, 0 # ${kf_megabyte}\n")
# A keyed camera clear of the object at every frame but not at a sub-frame between two
# (it crosses a still object at t = 2.5 s, frames at 2 and 3): the sub-frame is named.
file(WRITE ${KF_GENERATED}/still-at-origin.key "0, 0,0,0, 0,1,0, 0\n4, 0,0,0, 0,1,0, 0\n")
file(WRITE ${KF_GENERATED}/crossing-camera.txt "0, -12.5, 0, 0\n4, 7.5, 0, 0\n")
kf_bad_test(camera-path-close-at-a-subframe 1
            "keyframe: error: --camera path:[^ ]*crossing-camera.txt: the camera comes too close to the object at t = 2.375 s \\(frame 2, sub-frame 3\\): 0.625 from its origin, inside"
            --fps 1 --motion-blur 4 --shutter 1 --camera path:${KF_GENERATED}/crossing-camera.txt
            ${KF_GENERATED}/still-at-origin.key @OUT@/a_)
# The same for a planned camera that stands still: the object passes where `track` stands
# between its two frames (at the frames it is at the origin), at a sub-frame of a whole
# shutter; refused before anything is written, the options to change named.
file(WRITE ${KF_GENERATED}/through-the-camera.key
     "0, 0,0,0, 0,1,0, 0\n0.5, 1.3303, 0.8869, -2.9563, 0,1,0, 0\n1, 0,0,0, 0,1,0, 0\n")
kf_bad_test(camera-track-close-at-a-subframe 1
            "keyframe: error: --camera track: the object comes too close to the camera at t = 0.375 s \\(frame 0, sub-frame 3\\): 0.8416609443 from its origin, inside its bounding sphere of radius 1 \\(--object-radius\\): between two frames it passes where the camera stands. a higher --fps, a shorter --shutter or another --camera keeps it out"
            --quiet --fps 1 --camera track --motion-blur 4 --shutter 1 ${KF_GENERATED}/through-the-camera.key @OUT@/a_)
kf_cli_test(camera-path-clear-at-every-frame 0 "^keyframe: 5 frames"
            --fps 1 --camera path:${KF_GENERATED}/crossing-camera.txt ${KF_GENERATED}/still-at-origin.key @OUT@/a_)
kf_bad_test(long-line 1
            "long-line.key:2:1: error: line 2 is 1048597 bytes long, more than the limit of 65536: this does not look like a text file of numbers"
            ${KF_GENERATED}/long-line.key @OUT@/a_)
kf_add_test(bad.stdin-empty 0
            "<stdin>:1:1: error: the input is empty: expected lines of 't, x, y, z, xa, ya, za, theta'"
            LABELS cli COMMAND ${KF_TOOLS}/expect-exit --stdin /dev/null 1 ${KF_WORK}/stdin-empty
                               $<TARGET_FILE:keyframe> - ${KF_WORK}/stdin-empty/a_)
# Root reads any file whatever its mode, so the test drops to another user for it.
kf_add_test(bad.unreadable-input 0
            "keyframe: error: cannot open '[^']*/secret.key': Permission denied\nexit status 1, nothing written"
            SKIPPABLE LABELS cli
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/unreadable-input $<TARGET_FILE:keyframe> ${KF_WORK}/unreadable)

# Every example: it runs, and renders with the object wholly in view.
file(GLOB KF_EXAMPLES ${PROJECT_SOURCE_DIR}/examples/*.key)
foreach(example ${KF_EXAMPLES})
  get_filename_component(name ${example} NAME_WE)
  kf_cli_test(example.${name} 0 "keyframe: [0-9]+ frames?, " ${example} @OUT@/${name}_)
  add_test(NAME render.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/render-check $<TARGET_FILE:keyframe>
                   $<TARGET_FILE:mask_check> ${example} ${KF_WORK}/render/${name})
  set_tests_properties(render.${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;povray")
endforeach()

# Golden frames: every example as it is, and every mode. "NAME|EXAMPLE|OPTIONS".
set(KF_EXAMPLES_DIR ${PROJECT_SOURCE_DIR}/examples)
set(KF_GOLDEN_CASES
  "fly-by|fly-by|"
  "tumble|tumble|"
  "zigzag|zigzag|"
  "still|still|"
  "spin|spin|--spins"
  "eased-stop|eased-stop|"
  "catmull-rom|zigzag|--translation catmull-rom"
  "centripetal|fly-by|--translation centripetal"
  "chordal|fly-by|--translation chordal"
  "centripetal-time|fly-by|--translation centripetal --tangents time"
  "chordal-time|fly-by|--translation chordal --tangents time"
  "bezier|tumble|--rotation bezier"
  "squad|tumble|--rotation squad"
  "spin-bezier|spin|--spins --rotation bezier"
  "ease-out|eased-stop|--ease ease-out"
  "ease-whole|fly-by|--ease ease-in-out --ease-scope whole"
  "cubic-bezier|eased-stop|--ease cubic-bezier(0.3,-0.4,0.6,1.4)"
  "ease-table|eased-stop|--ease table:${KF_EXAMPLES_DIR}/slow-start.txt"
  "speed-constant|zigzag|--translation catmull-rom --speed constant"
  "speed-eased|fly-by|--translation centripetal --speed constant --ease ease-in-out --ease-scope whole"
  "camera-fixed|fly-by|--camera fixed"
  "camera-track|fly-by|--camera track"
  "camera-chase|zigzag|--camera chase"
  "camera-rigid|zigzag|--camera-smooth 0"
  "camera-direction|fly-by|--camera-direction 0,1,-0.5 --framing 0.6"
  "camera-path|fly-by|--camera path:${KF_CAMERA_DIR}/over-the-top.txt")
set(KF_GOLDEN_UPDATE)
foreach(case ${KF_GOLDEN_CASES})
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 example)
  list(LENGTH fields n)
  set(options)
  if(n GREATER 2)
    list(GET fields 2 option_text)
    separate_arguments(options UNIX_COMMAND "${option_text}")
  endif()
  set(args $<TARGET_FILE:keyframe> $<TARGET_FILE:golden_compare> ${name}
           ${KF_EXAMPLES_DIR}/${example}.key ${KF_WORK}/golden ${options})
  kf_add_test(golden.${name} 0 "(^|\n)[1-9][0-9]* golden files, 0 differ " LABELS golden
              COMMAND ${KF_TOOLS}/golden check ${args})
  list(APPEND KF_GOLDEN_UPDATE COMMAND ${KF_TOOLS}/golden update ${args})
endforeach()

# `make golden`: regenerate tests/golden/ on purpose (then read the diff).
add_custom_target(golden ${KF_GOLDEN_UPDATE} DEPENDS keyframe golden_compare VERBATIM)

# The camera's motion and aim, read back from the written scenes at 30 fps and checked
# against each mode's definition (tests/tools/camera_check.cpp, tests/cli/camera-motion).
# kf_camera_test(NAME KEYS "OPTIONS" CHECK...)
function(kf_camera_test name keys options)
  add_test(NAME camera.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/camera-motion $<TARGET_FILE:keyframe>
                   $<TARGET_FILE:camera_check> ${KF_WORK}/camera/${name} ${keys} "${options}" ${ARGN})
  set_tests_properties(camera.${name} PROPERTIES LABELS camera)
endfunction()
set(KF_ZIGZAG ${PROJECT_SOURCE_DIR}/examples/zigzag.key)
# frame: at a linear corner the camera's second difference is at most half the object's.
# The turn limits: 3 degrees a frame at 30 fps is the promise; frame keeps 2 (60
# degrees a second, a little more between grid points), chase 2.5 (75 a second).
kf_camera_test(frame-zigzag ${KF_ZIGZAG} "" aim smoother 0.5 turn 2.05 level framing 0.4 bounds)
kf_camera_test(frame-fly-by ${KF_EXAMPLE} "--framing 0.6" aim smoother 0.5 turn 2.05 framing 0.6 bounds)
# On a path of 1e5 units the object outruns any smoothing: the view still turns slowly.
kf_camera_test(frame-far ${KF_CAMERA_DIR}/far-path.key "" aim turn 2.05 framing 0.4 bounds)
# A short smoothing on a fast path: the turn bound, not the reach bound, sets the strength.
kf_camera_test(frame-fast ${KF_CAMERA_DIR}/fast-zigzag.key "--camera-smooth 0.1" aim turn 2.05 framing 0.4)
kf_camera_test(frame-rigid ${KF_ZIGZAG} "--camera-smooth 0" aim turn 0.000001 framing 0.4)
kf_camera_test(chase-zigzag ${KF_ZIGZAG} "--camera chase" aim turn 2.55 level behind 0.8 bounds)
kf_camera_test(chase-u-turn ${KF_CAMERA_DIR}/u-turn.key "--camera chase --translation catmull-rom"
               aim turn 2.55 level behind 0.8)
kf_camera_test(chase-far ${KF_CAMERA_DIR}/far-path.key "--camera chase" aim turn 2.55 behind 0.8)
kf_camera_test(chase-rigid ${KF_ZIGZAG} "--camera chase --camera-smooth 0" aim turn 2.55 behind 0.8)
kf_camera_test(track-zigzag ${KF_ZIGZAG} "--camera track" aim framing 0.4 bounds)
kf_camera_test(fixed-zigzag ${KF_ZIGZAG} "--camera fixed" fixed-aim turn 0)
kf_camera_test(path-keys ${KF_EXAMPLE} "--camera path:${KF_CAMERA_DIR}/over-the-top.txt"
               aim keys ${KF_CAMERA_DIR}/over-the-top.txt framing 0.4 sky 4 bounds)

# The camera frames the object on paths of a millimetre to 1e5 units, in every mode
# that follows it: rendered balls measured in pixels (tests/render/framing-check).
foreach(scale_case "mm|1e-3|2e-4" "unit|1|0.1" "hundred|100|1" "far|1e5|1")
  string(REPLACE "|" ";" fields "${scale_case}")
  list(GET fields 0 scale_name)
  list(GET fields 1 scale)
  list(GET fields 2 radius)
  foreach(mode frame chase track path)
    add_test(NAME render.framing-${mode}-${scale_name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/framing-check $<TARGET_FILE:keyframe>
                     $<TARGET_FILE:framing_check> $<TARGET_FILE:camera_check> ${mode} ${scale} ${radius}
                     ${KF_WORK}/framing/${mode}-${scale_name})
    set_tests_properties(render.framing-${mode}-${scale_name} PROPERTIES
      SKIP_RETURN_CODE 77 LABELS "render;povray")
  endforeach()
endforeach()

# The default scenery shows motion from a close camera at every scale: near the ground
# at the start of the path, and high in the middle of the longest one.
foreach(scenery_case "mm|1e-3|2e-4|0003|0006" "unit|1|0.1|0003|0006" "hundred|100|1|0003|0006"
                     "far-low|1e5|1|0003|0006" "far-high|1e5|1|0075|0078")
  string(REPLACE "|" ";" fields "${scenery_case}")
  list(GET fields 0 case_name)
  list(GET fields 1 scale)
  list(GET fields 2 radius)
  list(GET fields 3 first)
  list(GET fields 4 second)
  add_test(NAME render.scenery-${case_name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/scenery-check $<TARGET_FILE:keyframe>
                   $<TARGET_FILE:scenery_check> ${scale} ${radius} ${first} ${second}
                   ${KF_WORK}/scenery/${case_name})
  set_tests_properties(render.scenery-${case_name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;povray")
endforeach()

# A camera below the path sees the object from under the ground's level: the ground
# goes below the camera, not between the two.
add_test(NAME render.visible-from-below
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/visible-check $<TARGET_FILE:keyframe>
                 $<TARGET_FILE:colour_check> ${KF_EXAMPLE} 0020 ${KF_WORK}/visible-from-below
                 --camera-direction 0.45,-0.6,-1)
set_tests_properties(render.visible-from-below PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;povray")

# The default glider scales with --object-radius: a millimetre fly-by renders like the
# metre one, wholly in view in every frame.
add_test(NAME render.small-object
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/render-check $<TARGET_FILE:keyframe>
                 $<TARGET_FILE:mask_check> ${KF_CAMERA_DIR}/tiny-fly-by.key ${KF_WORK}/render/small-object
                 --object-radius 0.001)
set_tests_properties(render.small-object PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;povray")

# --trail shows in a render, and only where the trail projects: followed by the camera,
# and from the fixed camera that sees the whole path and every key.
foreach(trail_case "fly-by|${KF_EXAMPLE}|0020|" "zigzag-fixed|${KF_ZIGZAG}|0015|--camera fixed")
  string(REPLACE "|" ";" fields "${trail_case}")
  list(GET fields 0 case_name)
  list(GET fields 1 keys)
  list(GET fields 2 frame)
  list(GET fields 3 option_text)
  separate_arguments(trail_options UNIX_COMMAND "${option_text}")
  kf_add_test(render.trail-${case_name} 0 "trail_check: [1-9][0-9]* pixels differ, 0 of them" SKIPPABLE
              LABELS render povray
              COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/trail-check $<TARGET_FILE:keyframe>
                      $<TARGET_FILE:trail_check> ${keys} ${frame} ${KF_WORK}/trail/${case_name} ${trail_options})
endforeach()

kf_add_test(povray.key-transforms 0 "60 keys checked" SKIPPABLE LABELS povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pov/key-transforms $<TARGET_FILE:keyframe>
                    ${KF_WORK}/key-transforms)

kf_add_test(render.render-frames 0 "broken template stopped cleanly" SKIPPABLE LABELS render povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/render-frames-check $<TARGET_FILE:keyframe>
                    ${PROJECT_SOURCE_DIR}/tools/render-frames $<TARGET_FILE:png_pixels> ${KF_EXAMPLE}
                    ${PROJECT_SOURCE_DIR}/templates/default.inc ${KF_WORK}/render-frames)

# The plan's up-to-date rule, the chunks and an interrupt with more chunks than
# processes, with stand-ins for POV-Ray and ImageMagick (tests/tools/fake/): on every
# machine, POV-Ray or not, beside the real renders above.
foreach(part up-to-date chunks interrupt)
  if(part STREQUAL up-to-date)
    set(pass "fake-render-check: up to date: nothing rendered when nothing changed. a newer scene, a scene as old as its PNG, a missing PNG and a newer sub-frame rendered their frame alone. a newer template and a newer .inc beside it rendered all")
  elseif(part STREQUAL chunks)
    set(pass "fake-render-check: chunks: 31 frames in 4 chunks \\(0-7 8-15 16-23 24-30\\), 14 with gaps in 2-4 10-10 17-20 21-24 25-26, 31 blurred frames")
  else()
    set(pass "fake-render-check: interrupt: 15 chunks on 2 processes interrupted [^\n]*: none went on, nothing left behind. the rerun rendered the other")
  endif()
  kf_add_test(render.stand-ins-${part} 0 "${pass}" LABELS render
              COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/fake-render-check ${part} $<TARGET_FILE:keyframe>
                      ${PROJECT_SOURCE_DIR}/tools ${KF_EXAMPLE} ${KF_WORK}/stand-ins-${part})
endforeach()

# make render with sub-frames (keyframe --motion-blur N): the frames, the mean in linear
# light, and interrupts; three tests that run side by side (tests/render/blur-render-check).
foreach(part frames linear interrupt)
  if(part STREQUAL frames)
    set(pass "blur-render-check: [0-9]+ frames of 4 sub-frames, one PNG each and no sub-frame PNG left. a rerun rendered none. a touched and a changed sub-frame re-rendered their frame alone. a missing and an extra sub-frame stopped the plan. --motion-blur 1 pixel-equal to no blur. copies of the frame averaged within")
  elseif(part STREQUAL linear)
    set(pass "blur-render-check: the mean in linear light within [0-9.]+ levels \\([0-9.]+ for the mean of sRGB values\\). averaged two at a time within 1 level. a failing sub-frame named. no ImageMagick refused")
  else()
    set(pass "blur-render-check: [0-9]+ frames of 4 sub-frames interrupted by SIGINT, SIGTERM and a group's SIGINT: [0-9]+, [0-9]+ and [0-9]+ whole PNGs kept, nothing partial. the rerun rendered the other [0-9]+")
  endif()
  kf_add_test(render.blur-${part} 0 "${pass}" SKIPPABLE LABELS render povray
              COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/blur-render-check ${part} $<TARGET_FILE:keyframe>
                      ${PROJECT_SOURCE_DIR}/tools $<TARGET_FILE:png_pixels> ${KF_EXAMPLE}
                      ${PROJECT_SOURCE_DIR}/templates/default.inc ${CMAKE_CURRENT_SOURCE_DIR}/render/ball.inc
                      ${KF_WORK}/blur-${part})
endforeach()

# make render SCHEDULER=slurm on a private one-node Slurm cluster (tests/slurm/).
kf_add_test(render.slurm 0 "slurm-render-check: [0-9]+ frames through a Slurm job array, pixel-equal to a local render. a rerun after deleting 2 PNGs rendered 2. a frame that fails was named, [0-9]+ finished frames kept. [0-9]+ blurred frames of 3 sub-frames pixel-equal to a local render"
            SKIPPABLE LABELS render povray slurm
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm-render-check ${PROJECT_SOURCE_DIR}/tools
                    $<TARGET_FILE:keyframe> $<TARGET_FILE:png_pixels> ${KF_EXAMPLE}
                    ${PROJECT_SOURCE_DIR}/templates/default.inc ${KF_WORK}/slurm)
set_tests_properties(render.slurm PROPERTIES COST 90)  # about 50 s, mostly sbatch --wait's polling

# --motion-blur: a fast ball's streak spans the shutter's poses and keeps the frame's
# linear light, which averaging the sRGB values loses (tests/render/motion-blur-check).
kf_add_test(render.motion-blur-ball 0 "(^|\n)blur_check: streak [^\n]*: ok\n" SKIPPABLE LABELS render povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/motion-blur-check $<TARGET_FILE:keyframe>
                    ${PROJECT_SOURCE_DIR}/tools/render-frames $<TARGET_FILE:blur_check> ${KF_WORK}/motion-blur-ball)

# Editing one key re-renders only the frames whose scene changed.
kf_add_test(render.incremental 0 "edited one key: [1-9][0-9]* of [0-9]+ frames rewritten and re-rendered"
            SKIPPABLE LABELS render povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/incremental-render $<TARGET_FILE:keyframe>
                    ${PROJECT_SOURCE_DIR}/tools/render-frames ${KF_EXAMPLE} ${KF_WORK}/incremental)

# --poses and --keys: the tables equal the scenes, and the rates the differences of
# the frames' poses, in every interpolation mode (tests/poses/poses-run).
set(KF_POSES_PASS "poses_check: [0-9]+ rows match the scenes.*poses-run: rerun kept both tables")
foreach(case "linear|" "smooth|--translation catmull-rom --rotation bezier --ease ease"
        "squad|--translation centripetal --rotation squad --ease ease-in-out --camera chase"
        "constant|--speed constant --ease ease-out --ease-scope whole --camera track"
        "whole|--translation chordal --ease cubic-bezier(0.3,-0.4,0.7,1.4) --ease-scope whole")
  string(REGEX REPLACE "[|].*" "" label "${case}")
  string(REGEX REPLACE "^[^|]*[|]" "" options "${case}")
  separate_arguments(options UNIX_COMMAND "${options}")
  kf_add_test(poses.${label} 0 "${KF_POSES_PASS}" LABELS cli
              COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/poses/poses-run $<TARGET_FILE:keyframe>
                      $<TARGET_FILE:poses_check> ${KF_WORK}/poses-${label} ${KF_EXAMPLE} ${options})
endforeach()
kf_add_test(poses.spins 0 "${KF_POSES_PASS}" LABELS cli
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/poses/poses-run $<TARGET_FILE:keyframe>
                    $<TARGET_FILE:poses_check> ${KF_WORK}/poses-spins
                    ${PROJECT_SOURCE_DIR}/examples/spin.key --spins --rotation bezier)
kf_add_test(poses.eased-stop 0 "${KF_POSES_PASS}" LABELS cli
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/poses/poses-run $<TARGET_FILE:keyframe>
                    $<TARGET_FILE:poses_check> ${KF_WORK}/poses-eased-stop
                    ${PROJECT_SOURCE_DIR}/examples/eased-stop.key)
kf_cli_test(poses-stdout 0 "^frame,time,x,y,z,qw,qx,qy,qz,camera_x,camera_y,camera_z,look_at_x,look_at_y,look_at_z,angle,speed,angular_speed\n0,0,-2.5,0,1.5,1,0,0,0,[^\n]*,1.6027753707,23.3333333333\n"
            --poses - ${KF_EXAMPLE} @OUT@/a_)
kf_cli_test(keys-stdout 0 "^key,time,frame,x,y,z,qw,qx,qy,qz\n0,0,0,-2.5,0,1.5,1,0,0,0\n1,1.5,45,-0.8,0.8,0,0.9537169507,0.3007057995,0,0\n2,3,90,1.2,1.2,0,0.7071067812,0,0.7071067812,0\n3,4,120,2.5,0.7,1.5,0,0,1,0\n"
            --keys - ${KF_EXAMPLE} @OUT@/a_)
# --tangents time: only with a smooth curve; velocity continuity is tested in
# tests/unit/test_interpolate.cpp (TimeTangents.*).
kf_bad_test(tangents-need-a-smooth-curve 2 "keyframe: error: --tangents time shapes a smooth curve: give --translation catmull-rom, centripetal or chordal, or --rotation bezier or squad"
            --tangents time ${KF_EXAMPLE} @OUT@/a_)
kf_cli_test(tangents-time 0 "^keyframe: 121 frames"
            --tangents time --rotation squad ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(poses-both-stdout 2 "keyframe: error: --poses and --keys cannot both write to standard output"
            --poses - --keys - ${KF_EXAMPLE} @OUT@/a_)
# A table never replaces a file of the run: each is refused before anything is written.
kf_bad_test(poses-over-frame 2 "keyframe: error: --poses: '[^']*/a_0007.pov' is named as a frame \\(OUTPREFIX \\+ digits \\+ .pov or .png\\), which the run writes or removes"
            --poses @OUT@/a_0007.pov ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(poses-over-stale-png 2 "keyframe: error: --poses: '[^']*/a_0200.png' is named as a frame"
            --poses @OUT@/../bad.poses-over-stale-png/a_0200.png ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(poses-over-input 2 "keyframe: error: --poses: '[^']*fly-by.key' would overwrite the keyframe file"
            --poses ${KF_EXAMPLE} ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(poses-over-template-copy 2 "keyframe: error: --poses: '[^']*/default.inc' would overwrite the template's copy beside the frames"
            --poses @OUT@/default.inc ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(poses-over-trail 2 "keyframe: error: --keys: '[^']*/a_trail.inc' would overwrite the trail include"
            --keys @OUT@/a_trail.inc ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(keys-over-poses 2 "keyframe: error: --poses: '[^']*/t.csv' would overwrite the --keys table"
            --poses @OUT@/t.csv --keys @OUT@/./t.csv ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(poses-folder 2 "keyframe: error: --poses: '/tmp' is a folder"
            --poses /tmp ${KF_EXAMPLE} @OUT@/a_)
# (through sh: CMake drops an empty argument)
kf_add_test(bad.poses-empty 0 "keyframe: error: --poses: needs a file name \\(or - for standard output\\)\n.*exit status 2\n, nothing written" LABELS cli
            COMMAND sh -c "\"$0\" --poses '' \"$1\" \"$2\"/a_ 2>&1 || echo \"exit status $?\" && ! ls \"$2\"/a_* 2>/dev/null && echo ', nothing written'"
                    $<TARGET_FILE:keyframe> ${KF_EXAMPLE} ${KF_WORK}/bad.poses-empty)
kf_bad_test(keys-unwritable 1 "keyframe: error: cannot create a file beside '/proc/keys.csv'"
            --keys /proc/keys.csv ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(poses-unwritable 1 "keyframe: error: cannot create a file beside '/proc/poses.csv'"
            --poses /proc/poses.csv ${KF_EXAMPLE} @OUT@/a_)

# --gltf: the asset alone (no OUTPREFIX: no frames), a rerun that changes nothing, and
# every refusal before anything is written. What the asset holds: tests/gltf/ and
# tests/unit/test_gltf_*.cpp.
kf_add_test(cli.gltf-alone 0 "^keyframe: glTF [^ ]*/a.glb: object translation exact \\(LINEAR, 4 keys\\), rotation exact \\(LINEAR, 4 keys\\). camera baked \\(121 frames\\), yfov baked \\(KHR_animation_pointer\\) \\(written\\)\nkeyframe: glTF [^\n]*\\(unchanged\\)\nfiles: a.glb\n$"
            LABELS cli
            COMMAND sh -c "rm -rf \"$2\" && \"$0\" --gltf \"$2\"/a.glb \"$1\" 2>&1 && \"$0\" --gltf \"$2\"/a.glb \"$1\" 2>&1 && echo files: $(ls \"$2\")"
                    $<TARGET_FILE:keyframe> ${KF_EXAMPLE} ${KF_WORK}/cli.gltf-alone)
kf_cli_test(gltf-beside-frames 0 "^keyframe: 121 frames[^\n]*\nkeyframe: glTF [^ ]*/a.gltf: object translation exact \\(CUBICSPLINE, 4 keys\\), rotation baked \\(121 frames\\). camera baked \\(121 frames\\), yfov constant \\(40 degrees\\) \\(written\\)\n$"
            --gltf @OUT@/a.gltf --translation catmull-rom --rotation squad --camera fixed ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-extension 2 "keyframe: error: --gltf: '[^']*/a.obj' must end in .glb \\(one binary file\\) or .gltf \\(JSON and a .bin\\)"
            --gltf @OUT@/a.obj ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-unwritable 1 "keyframe: error: --gltf: cannot create a file beside '/proc/a.glb'"
            --gltf /proc/a.glb ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-mesh-invalid 1 "keyframe: error: --gltf-mesh: '[^']*not-gltf.glb' is not a valid glTF asset: "
            --gltf @OUT@/a.glb --gltf-mesh ${CMAKE_CURRENT_SOURCE_DIR}/bad/gltf/not-gltf.glb ${KF_EXAMPLE} @OUT@/a_)
kf_cli_test(check-gltf-mesh 1 "keyframe: error: --gltf-mesh: '[^']*no-mesh.gltf' has no mesh in its scene"
            --check --gltf @OUT@/a.glb --gltf-mesh ${CMAKE_CURRENT_SOURCE_DIR}/bad/gltf/no-mesh.gltf ${KF_EXAMPLE})
kf_bad_test(gltf-mesh-no-mesh 1 "keyframe: error: --gltf-mesh: '[^']*no-mesh.gltf' has no mesh in its scene"
            --gltf @OUT@/a.glb --gltf-mesh ${CMAKE_CURRENT_SOURCE_DIR}/bad/gltf/no-mesh.gltf ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-mesh-missing 2 "keyframe: error: --gltf-mesh: File does not exist: [^\n]*missing.glb"
            --gltf @OUT@/a.glb --gltf-mesh @OUT@/missing.glb ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-mesh-without-gltf 2 "keyframe: error: --gltf-mesh shapes the --gltf asset: give --gltf FILE.glb too"
            --gltf-mesh ${CMAKE_CURRENT_SOURCE_DIR}/bad/gltf/no-mesh.gltf ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-bake-without-gltf 2 "keyframe: error: --gltf-bake shapes the --gltf asset: give --gltf FILE.glb too"
            --gltf-bake ${KF_EXAMPLE} @OUT@/a_)
kf_cli_test(gltf-bake 0 "^keyframe: 121 frames[^\n]*\nkeyframe: glTF [^ ]*/a.glb: object translation baked \\(121 frames\\), rotation baked \\(121 frames\\). camera baked \\(121 frames\\), yfov baked \\(KHR_animation_pointer\\) \\(written\\)\n$"
            --gltf @OUT@/a.glb --gltf-bake ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-over-mesh 2 "keyframe: error: --gltf: '[^']*no-mesh.gltf' would overwrite the --gltf-mesh model"
            --gltf ${CMAKE_CURRENT_SOURCE_DIR}/bad/gltf/no-mesh.gltf --gltf-mesh ${CMAKE_CURRENT_SOURCE_DIR}/bad/gltf/no-mesh.gltf ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-over-poses 2 "keyframe: error: --poses: '[^']*/a.glb' would overwrite the --gltf asset"
            --poses @OUT@/a.glb --gltf @OUT@/a.glb ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-buffer-over-keys 2 "keyframe: error: --keys: '[^']*/a.bin' would overwrite the --gltf asset's buffer"
            --keys @OUT@/a.bin --gltf @OUT@/a.gltf ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(trail-without-outprefix 2 "keyframe: error: --trail draws the path in the frames: give OUTPREFIX"
            --trail --gltf @OUT@/a.glb ${KF_EXAMPLE})

# --gltf: one glTF 2.0 asset of the whole animation (tests/gltf/gltf-run). For each case
# the Khronos validator (npm, installed by make test into the build tree) finds no
# error and no warning, and tests/tools/gltf_check, sampling the asset by glTF's own
# rules, finds every frame's pose in it; --exact and --baked say which channels must
# hold the keys themselves and which one key a frame, --dense 10 checks the exact ones
# against a pose table at 10 times the frame rate, between the frames.
set(KF_GLTF_RUN ${CMAKE_CURRENT_SOURCE_DIR}/gltf/gltf-run)
set(KF_GLTF_VALIDATOR ${CMAKE_BINARY_DIR}/gltf-validator/node_modules)
set(KF_GLTF_VALIDATE_PASS "validate: 1 file, 0 errors, 0 warnings \\(gltf-validator 2.0.0-dev.3.10\\)")
set(KF_GLTF_SUMMARY "gltf_check: [0-9]+ frames?, [45] channels \\(object translation [^\n]*largest error: position ")
set(KF_GLTF_CHECK_PASS "(^|\n)${KF_GLTF_SUMMARY}")
# kf_gltf_case(NAME KEYS ASSET "CASE OPTIONS" CHECK_REGEX KEYFRAME OPTIONS...)
function(kf_gltf_case name keys asset case_options check_regex)
  separate_arguments(case_args UNIX_COMMAND "${case_options}")
  set(tools $<TARGET_FILE:keyframe> $<TARGET_FILE:gltf_check> ${KF_GLTF_VALIDATOR})
  kf_add_test(gltf.validate-${name} 0 "${KF_GLTF_VALIDATE_PASS}" SKIPPABLE LABELS gltf
              COMMAND ${KF_GLTF_RUN} validate ${tools} ${KF_WORK}/gltf/validate-${name} ${keys} ${asset}
                      ${case_args} -- ${ARGN})
  kf_add_test(gltf.check-${name} 0 "${check_regex}" LABELS gltf
              COMMAND ${KF_GLTF_RUN} check ${tools} ${KF_WORK}/gltf/check-${name} ${keys} ${asset}
                      ${case_args} -- ${ARGN})
endfunction()
# Every example as it is: linear and slerp at linear timing, so the object's channels
# are the keys (tumble's last two keys are a half turn apart: the exporter adds the
# curve's midpoint between them, so its rotation holds more than the keys).
foreach(example ${KF_EXAMPLES})
  get_filename_component(name ${example} NAME_WE)
  set(claims "--exact translation,rotation --baked camera")
  if(name STREQUAL "tumble")
    set(claims "--exact translation --baked camera")
  endif()
  kf_gltf_case(example-${name} ${example} ${name}.glb "${claims}" "${KF_GLTF_CHECK_PASS}")
endforeach()
# Every mode. "NAME|EXAMPLE|CASE OPTIONS|KEYFRAME OPTIONS"
set(KF_GLTF_EXACT "--exact translation,rotation --baked camera")
set(KF_GLTF_CUBIC "--exact translation:cubic,rotation --baked camera --dense 10")
foreach(case "linear|fly-by|${KF_GLTF_EXACT} --dense 10|"
        "catmull-rom|zigzag|${KF_GLTF_CUBIC}|--translation catmull-rom"
        "centripetal|fly-by|${KF_GLTF_CUBIC}|--translation centripetal"
        "chordal|fly-by|${KF_GLTF_CUBIC}|--translation chordal"
        "tangents-time|fly-by|${KF_GLTF_CUBIC}|--translation catmull-rom --tangents time"
        "bezier|tumble|--exact translation --baked rotation,camera|--rotation bezier"
        "squad|tumble|--exact translation --baked rotation,camera|--rotation squad"
        "spins|spin|--exact translation --baked rotation,camera|--spins"
        "spins-bezier|spin|--exact translation --baked rotation,camera|--spins --rotation bezier"
        "ease-in-out|eased-stop|--baked translation,rotation,camera|--ease ease-in-out"
        "ease-whole|fly-by|--baked translation,rotation,camera|--ease ease-in-out --ease-scope whole"
        "speed-constant|zigzag|--baked translation,camera|--translation catmull-rom --speed constant"
        "camera-chase|zigzag|${KF_GLTF_EXACT}|--camera chase"
        "camera-fixed|fly-by|${KF_GLTF_EXACT}|--camera fixed"
        "camera-path|fly-by|${KF_GLTF_EXACT}|--camera path:${KF_CAMERA_DIR}/over-the-top.txt"
        "bake|fly-by|--baked translation,rotation,camera,yfov|--gltf-bake"
        "bake-catmull-rom|zigzag|--baked translation,rotation,camera,yfov|--gltf-bake --translation catmull-rom"
        "bake-tumble|tumble|--baked translation,rotation,camera,yfov|--gltf-bake")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 example)
  list(GET fields 2 claims)
  list(LENGTH fields n)
  set(options)
  if(n GREATER 3)
    list(GET fields 3 option_text)
    separate_arguments(options UNIX_COMMAND "${option_text}")
  endif()
  set(regex "${KF_GLTF_CHECK_PASS}")
  if(claims MATCHES "--dense")
    set(regex "${KF_GLTF_CHECK_PASS}[^\n]*between frames \\([0-9]+ rows\\)")
  endif()
  kf_gltf_case(${name} ${PROJECT_SOURCE_DIR}/examples/${example}.key a.glb "${claims}" "${regex}" ${options})
endforeach()
# Keys from t = 1.25 s, unevenly timed, far from the origin: glTF's time starts at the
# first frame, the keys fall between frames, and float32 holds a position of 1000.
file(WRITE ${KF_GENERATED}/gltf-late.key
     "1.25, 1000, 2, -3, 0,1,0, 10\n2.0, 1003, 2.5, -1, 1,1,0, 60\n3.1, 1001, 4, 2, 0,0,1, -30\n3.95, 998, 3, 0, 1,0,1, 120\n")
kf_gltf_case(late-keys ${KF_GENERATED}/gltf-late.key a.glb "${KF_GLTF_EXACT} --dense 10"
             "${KF_GLTF_CHECK_PASS}[^\n]*between frames")
kf_gltf_case(late-keys-cubic ${KF_GENERATED}/gltf-late.key a.glb "${KF_GLTF_CUBIC}"
             "${KF_GLTF_CHECK_PASS}[^\n]*between frames" --translation catmull-rom --tangents time)
# A path of 1e5 units, and a millimetre one (positions measured against the radius).
kf_gltf_case(far ${KF_CAMERA_DIR}/far-path.key a.glb "${KF_GLTF_EXACT}" "${KF_GLTF_CHECK_PASS}")
kf_gltf_case(tiny ${KF_CAMERA_DIR}/tiny-fly-by.key a.glb "${KF_GLTF_EXACT}" "${KF_GLTF_CHECK_PASS}"
             --object-radius 0.001)
# --gltf-mesh: the user's model under the object node, its own animation kept after ours.
kf_gltf_case(mesh ${KF_EXAMPLE} a.glb "--mesh ${KF_GLTF_EXACT}"
             "(^|\n)gltf_check: [^\n]* and 1 more animations of the mesh, [1-9][0-9]* triangles facing their normals")
# track zooms: its yfov is animated through KHR_animation_pointer, one key a frame.
kf_gltf_case(camera-track ${KF_EXAMPLE} a.glb "${KF_GLTF_EXACT} --baked yfov"
             "(^|\n)gltf_check: [^\n]*camera yfov baked LINEAR 121 keys[)], [^\n]*largest error: [^\n]* [(]animated[)]"
             --camera track)
# .gltf with its .bin, and either kind written by a run without OUTPREFIX (nothing else).
kf_gltf_case(gltf-file ${KF_EXAMPLE} a.gltf "${KF_GLTF_EXACT}" "${KF_GLTF_CHECK_PASS}")
kf_gltf_case(alone ${KF_EXAMPLE} a.glb "--alone ${KF_GLTF_EXACT}"
             "gltf-run: without OUTPREFIX keyframe wrote only a.glb \n${KF_GLTF_SUMMARY}")
kf_gltf_case(alone-gltf ${KF_EXAMPLE} a.gltf "--alone ${KF_GLTF_EXACT}"
             "gltf-run: without OUTPREFIX keyframe wrote only a.bin a.gltf \n${KF_GLTF_SUMMARY}")
# The check fails on an axis left unconverted or mirrored the wrong way, naming the
# first mismatch: the object's position, or with the object at the origin unturned in
# the first frame, the camera's.
foreach(case "unconverted|fly-by|--no-axis-conversion|object translation: expected <-2.5, 0, 1.5>, got <-2.5, 0, -1.5>|"
        "mirror-x|fly-by|--mirror x|object translation: expected <-2.5, 0, 1.5>, got <2.5, 0, -1.5>|"
        "camera-unconverted|tumble|--no-axis-conversion|camera translation: expected <[^>]*>, got <|--rotation bezier"
        "camera-mirror-y|tumble|--mirror y|camera translation: expected <[^>]*>, got <|--rotation bezier")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 example)
  list(GET fields 2 sabotage_text)
  separate_arguments(sabotage UNIX_COMMAND "${sabotage_text}")
  list(GET fields 3 message)
  list(LENGTH fields n)
  set(options)
  if(n GREATER 4)
    list(GET fields 4 option_text)
    separate_arguments(options UNIX_COMMAND "${option_text}")
  endif()
  kf_add_test(gltf.axes-${name} 1 "(^|\n)gltf_check: frame 0 \\(t = 0\\): ${message}" LABELS gltf
              COMMAND ${KF_GLTF_RUN} check $<TARGET_FILE:keyframe> $<TARGET_FILE:gltf_check> ${KF_GLTF_VALIDATOR}
                      ${KF_WORK}/gltf/axes-${name} ${PROJECT_SOURCE_DIR}/examples/${example}.key a.glb
                      ${sabotage} -- ${options})
endforeach()

# make plots' drawing: both files, the panels, refusals and a failing gnuplot.
kf_add_test(plots.motion 0 "plot-check: wrote motion.png \\(1100x780\\).*refused, naming it.*nothing partial left"
            SKIPPABLE LABELS cli
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plots/plot-check $<TARGET_FILE:keyframe>
                    ${PROJECT_SOURCE_DIR}/tools/plot-motion ${PROJECT_SOURCE_DIR}/examples/eased-stop.key
                    ${KF_WORK}/plots)

# make video, gif, preview and sheet (docs/viewing.md): tools/encode and tools/sheet on
# tiny frames, then the make targets themselves with the keyframe built here.
kf_add_test(video.encode 0 "encode-check: 49 frames at 12 fps, h264 yuv420p with its index first, and a GIF of 49. a rerun encoded nothing. an edited key, a new FPS and a shorter animation were encoded again. 65x49 at 2.997 fps padded to 66x50"
            SKIPPABLE LABELS video render povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video/encode-check $<TARGET_FILE:keyframe>
                    ${PROJECT_SOURCE_DIR}/tools ${KF_EXAMPLE} ${KF_WORK}/video-encode)
# The frame rate ffmpeg reads the frames at, with stand-ins for ffmpeg and ffprobe
# (tests/tools/fake/): on every machine, ffmpeg or not, beside video.encode.
kf_add_test(video.encode-stand-ins 0 "fake-encode-check: 49 frames read at 12 and 29.97 fps \\(the image input's -framerate\\) for the MP4 and both GIF passes. a rerun ran no ffmpeg, a new rate encoded again"
            LABELS video
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video/fake-encode-check ${PROJECT_SOURCE_DIR}/tools
                    ${KF_WORK}/video-encode-stand-ins)
kf_add_test(video.encode-failure 0 "encode-failure: a garbage and a cut frame named, a missing frame named, an interrupt: nothing partial, the old video kept"
            SKIPPABLE LABELS video
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video/encode-failure ${PROJECT_SOURCE_DIR}/tools
                    ${KF_WORK}/video-encode-failure)
kf_add_test(video.sheet 0 "sheet-check: 12 frames with the keys, every frame of 5, 12 evenly spread of 100 beside 20 keys. 4x3 tiles. bad input named, nothing written"
            SKIPPABLE LABELS video
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video/sheet-check ${PROJECT_SOURCE_DIR}/tools ${KF_WORK}/video-sheet)
kf_add_test(video.make-targets 0 "make-targets: make video, gif, sheet and plots made their files. a second make video encoded nothing. make preview made 49 frames of 32x24 and its GIF, the full-quality frames untouched, no blur unless asked"
            SKIPPABLE LABELS video render povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video/make-targets ${PROJECT_SOURCE_DIR}
                    $<TARGET_FILE_DIR:keyframe> $<TARGET_FILE:png_pixels> ${KF_EXAMPLE} ${KF_WORK}/video-make-targets)

# What make itself costs (tests/make/): a package check remembered until a package is
# removed; a configure only when the build folder's options change.
kf_add_test(make.package-stamps 0 "package-stamps: a stamped check asks dpkg nothing. a package removed after it, or during it, is found missing" SKIPPABLE
            LABELS make COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make/package-stamps ${PROJECT_SOURCE_DIR} ${KF_WORK}/make-package-stamps)
kf_add_test(make.configure-once 0 "configure-once: a new folder configured with Ninja. make build and make build-tests with nothing changed configured nothing" SKIPPABLE
            LABELS make COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make/configure-once ${PROJECT_SOURCE_DIR} ${KF_WORK}/make-configure-once)

# The glTF asset as Blender imports it (tests/blender/blender-run, blender_check.py):
# the object's and the camera's world matrices at every frame against the scenes, and
# the lens. Blender 3.4 slerps no glTF LINEAR rotation (it interpolates each quaternion
# component) and drops CUBICSPLINE tangents, so the assets that must match have every
# channel a key a frame: --gltf-bake (as make render writes it), or a mode that is
# baked anyway (--rotation squad); blender.nlerp pins that difference on the default
# asset (docs/gltf-blender.md).
set(KF_BLENDER_PASS "blender_check: 121 frames, object and camera within [0-9.e-]+ of the scenes")
kf_add_test(blender.glb 0 "KHR_animation_pointer channel[^\n]*not imported.*${KF_BLENDER_PASS}"
            SKIPPABLE LABELS blender
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender-run $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${KF_WORK}/blender-glb glb pass --gltf-bake)
kf_add_test(blender.catmull-rom 0 "${KF_BLENDER_PASS}"
            SKIPPABLE LABELS blender
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender-run $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${KF_WORK}/blender-catmull-rom glb pass --translation catmull-rom --rotation bezier --gltf-bake)
kf_add_test(blender.gltf 0 "${KF_BLENDER_PASS}.*the object's z flipped failed the check"
            SKIPPABLE LABELS blender
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender-run $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${KF_WORK}/blender-gltf gltf mirrored --camera fixed --rotation squad)
kf_add_test(blender.nlerp 0 "blender-run: the exact LINEAR rotation is off between keys in Blender"
            SKIPPABLE LABELS blender
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender-run $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${KF_WORK}/blender-nlerp glb nlerp)

# Every test with a pass regex checks its exit status: it was added by kf_add_test or
# kf_expect, which run it under a wrapper that prints "test failed: " on a wrong
# status and fail on that line. A pass regex set any other way (set_tests_properties,
# set_property, the fail regex copied by hand) would let CTest ignore the status, so
# it stops the configuration. Last in this file, when every test here exists
# (get_test_property sees only this directory's tests: a subdirectory with tests of
# its own would end with this check too).
get_property(kf_checked GLOBAL PROPERTY KF_STATUS_CHECKED_TESTS)
get_property(kf_all_tests DIRECTORY PROPERTY TESTS)
foreach(test ${kf_all_tests})
  get_test_property(${test} PASS_REGULAR_EXPRESSION pass)
  if(NOT "${pass}" STREQUAL "NOTFOUND" AND NOT test IN_LIST kf_checked)
    message(FATAL_ERROR "test ${test} has a PASS_REGULAR_EXPRESSION but does not check its exit "
                        "status: add it with kf_add_test() (tests/CMakeLists.txt)")
  endif()
endforeach()
