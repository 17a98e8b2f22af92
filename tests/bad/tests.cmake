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
            LABELS cli COMMAND ${KF_CHECKERS}/expect-exit --stdin /dev/null 1 ${KF_WORK}/stdin-empty
                               $<TARGET_FILE:keyframe> - ${KF_WORK}/stdin-empty/a_)
# Root reads any file whatever its mode, so the test drops to another user for it.
kf_add_test(bad.unreadable-input 0
            "keyframe: error: cannot open '[^']*/secret.key': Permission denied\nexit status 1, nothing written"
            SKIPPABLE LABELS cli
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/unreadable-input $<TARGET_FILE:keyframe> ${KF_WORK}/unreadable)
