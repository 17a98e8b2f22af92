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
            ${KF_CHECKERS}/expect-exit --stdin ${KF_EXAMPLE} 0 ${KF_WORK}/stdin $<TARGET_FILE:keyframe> - ${KF_WORK}/stdin/a_)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/three-fields.txt "0, 1, 2\n")
kf_add_test(cli.stdin-error 0 "<stdin>:1:8: error: too few fields" LABELS cli COMMAND
            ${KF_CHECKERS}/expect-exit --stdin ${CMAKE_CURRENT_BINARY_DIR}/generated/three-fields.txt 1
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
            "\\(21 written, 0 unchanged, 21 stale frame files removed\\)\na_0000.pov [^\n]*a_0020.pov a_frames.txt default.inc keep.txt"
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
set_tests_properties(cli.kill PROPERTIES COST 100)  # among the longest tests: started early

# A full disk, a read-only filesystem and a failing close(): caught, and no half file.
add_library(fail_io MODULE checkers/fail_io.cpp)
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



# Every example runs.
foreach(example ${KF_EXAMPLES})
  get_filename_component(name ${example} NAME_WE)
  kf_cli_test(example.${name} 0 "keyframe: [0-9]+ frames?, " ${example} @OUT@/${name}_)
endforeach()

# No output over an input: each file the run reads (the list load_animation keeps) is
# refused as an output, before anything is written (tests/cli/output-over-input); the
# keyframe file's own case is tests/poses' poses-over-input.
foreach(case "ease-table|--poses|the --ease table" "camera-path|--keys|the camera path file"
             "mesh|--gltf|the --gltf-mesh model" "template|--poses|the template")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 input)
  list(GET case 1 option)
  list(GET case 2 what)
  kf_add_test(cli.output-over-${input} 0
              "keyframe: error: ${option}: '[^']*' would overwrite ${what}\nexit status 2, ${input} unchanged, nothing written\n$"
              LABELS cli
              COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/output-over-input $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                      ${PROJECT_SOURCE_DIR}/templates/default.inc ${KF_WORK}/output-over-${input} ${input})
endforeach()
