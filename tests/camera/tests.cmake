# The camera's motion and aim, read back from the written scenes at 30 fps and checked
# against each mode's definition (tests/checkers/camera_check.cpp, tests/cli/camera-motion).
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
