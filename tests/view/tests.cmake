# The viewer's matte and POV-Ray's frame agree (tests/view/matte-agreement): a sphere
# as the viewer's --gltf-mesh and as POV-Ray's template, in every camera mode, on
# paths of a millimetre, a unit and 1e5 units; one test a scale, its five modes in
# turn (a render of a ball at 320x240 takes a fraction of a second).
foreach(scale_case "mm|1e-3|1e-4" "unit|1|0.1" "far|1e5|1")
  string(REPLACE "|" ";" fields "${scale_case}")
  list(GET fields 0 scale_name)
  list(GET fields 1 scale)
  list(GET fields 2 radius)
  kf_add_test(view.matte-${scale_name} 0 "(^|\n)matte-agreement: scale [^\n]*: 5 modes agree\n" SKIPPABLE
              LABELS view povray
              COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/matte-agreement $<TARGET_FILE:keyframe>
                      $<TARGET_FILE:sphere_glb> $<TARGET_FILE:matte_compare> ${scale} ${radius}
                      ${KF_WORK}/view/matte-${scale_name})
endforeach()

# The same with the ball off the object's origin (tests/view/ball-offset.inc), at unit
# scale in frame and chase, at frame 27, where the path has the object turned about y
# and x: the ball is where the object's orientation puts it, in both.
kf_add_test(view.matte-offset 0 "(^|\n)matte-agreement: scale 1, [^\n]*off the object's origin: 2 modes agree\n"
            SKIPPABLE LABELS view povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/matte-agreement $<TARGET_FILE:keyframe>
                    $<TARGET_FILE:sphere_glb> $<TARGET_FILE:matte_compare> 1 0.1
                    ${KF_WORK}/view/matte-offset --offset frame chase)

# The viewer's shadow where POV-Ray's is (tests/view/shadow-agreement): frame 36 of
# examples/fly-by.key, the default template, at 320x240.
kf_add_test(view.shadow-agreement 0 "(^|\n)shadow-agreement: [^\n]*: the shadows agree\n" SKIPPABLE
            LABELS view povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/shadow-agreement $<TARGET_FILE:keyframe>
                    $<TARGET_FILE:shadow_compare> ${KF_EXAMPLE} 36 ${KF_WORK}/view/shadow-agreement)

# matte_compare tells a ball 5 % higher, one elsewhere and a place 2 px off from the
# ball it measures (tests/view/matte-compare-check): the test above can fail.
kf_add_test(view.matte-compare-fails 0 "(^|\n)matte-compare-check: [^\n]* told apart\n" SKIPPABLE
            LABELS view povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/matte-compare-check $<TARGET_FILE:keyframe>
                    $<TARGET_FILE:matte_compare> ${KF_WORK}/view/matte-compare-check)

# An edit of the template's scenery block (its dark squares made red) shows in the
# ground's pixels of POV-Ray's frame, of the viewer's screenshot and, saved over the
# window's template, of the window; a malformed block line saved there is an error at
# its line and column, and the red animation stays (tests/view/scenery-edit).
kf_add_test(view.scenery-edit 0 "(^|\n)scenery-edit: [^\n]*: red ground in POV-Ray's frame, the screenshot and the window\n"
            SKIPPABLE LABELS view povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/scenery-edit $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${PROJECT_SOURCE_DIR}/templates/default.inc 36 ${KF_WORK}/view/scenery-edit)
set_tests_properties(view.scenery-edit PROPERTIES TIMEOUT 120)

# Every object of a scene file drawn where the frames' camera puts it (tests/view/
# several-objects): the glider, a `pov` include's bounding sphere and a mesh, each
# found in its own colour about its centre as --poses' numbers project it; with
# --trail, each object's trail through its places.
kf_add_test(view.several-objects 0 "(^|\n)several-objects: 3 objects in 3 frames, each [^\n]*: the glider, a bounding sphere and a mesh; each object's trail through its places \\([0-9]+ of 12\\)\n"
            SKIPPABLE LABELS view
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/several-objects $<TARGET_FILE:keyframe>
                    $<TARGET_FILE:sphere_glb> ${KF_WORK}/view/several-objects)
