# kf_bad_files(DIR EXT PREFIX ARGS...): every DIR/NAME.EXT gives the message in
# DIR/NAME.expect, status 1, no output: the test bad.PREFIXNAME runs keyframe ARGS, in
# which @FILE@ is DIR/NAME.EXT.
function(kf_bad_files dir ext prefix)
  file(GLOB files ${dir}/*.${ext})
  foreach(bad ${files})
    get_filename_component(name ${bad} NAME_WE)
    file(READ ${dir}/${name}.expect expected)
    # An edited .expect file reconfigures, so the test never runs an old regex.
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${dir}/${name}.expect)
    string(STRIP "${expected}" expected)
    string(REPLACE "@FILE@" "${bad}" args "${ARGN}")
    kf_bad_test(${prefix}${name} 1 "${expected}" ${args})
  endforeach()
endfunction()
# Every bad input in bad/.
kf_bad_files(${CMAKE_CURRENT_SOURCE_DIR}/bad key "" @FILE@ @OUT@/a_)
# Every bad camera path in bad/camera/, with --camera path:NAME.txt.
kf_bad_files(${CMAKE_CURRENT_SOURCE_DIR}/bad/camera txt camera-path- --camera path:@FILE@ ${KF_EXAMPLE} @OUT@/a_)
# Every bad scene file in bad/scene/ (the key files and include beside them are what
# the scenes name): the scene file's own errors at its line:col, a named key file's at
# its own; every bad line and every bad file reported, not the first alone.
kf_bad_files(${CMAKE_CURRENT_SOURCE_DIR}/bad/scene txt scene- @FILE@ @OUT@/a_)
# --camera chase:NAME and track:NAME name an object of the scene file.
set(KF_SCENE_TWO ${CMAKE_CURRENT_SOURCE_DIR}/bad/scene/two-objects.scene)
kf_bad_test(scene-chase-nobody 2 "keyframe: error: --camera: [^ ]*two-objects.scene has no object named 'nobody' \\(its objects: a, b\\)"
            --camera chase:nobody ${KF_SCENE_TWO} @OUT@/a_)
kf_bad_test(scene-track-nobody 2 "keyframe: error: --camera: [^ ]*two-objects.scene has no object named 'nobody' \\(its objects: a, b\\)"
            --camera track:nobody ${KF_SCENE_TWO} @OUT@/a_)
kf_bad_test(scene-track-name-of-a-key-file 2
            "keyframe: error: --camera track:a names an object of a scene file, and [^ ]*fly-by.key is a key file: its one object is filmed with --camera track"
            --camera track:a ${KF_EXAMPLE} @OUT@/a_)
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
