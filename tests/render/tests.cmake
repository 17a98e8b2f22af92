# The example scene files (examples/scene/), which the golden cases use too.
set(KF_SCENE_DIR ${PROJECT_SOURCE_DIR}/examples/scene)

# Every example renders with the object wholly in view.
foreach(example ${KF_EXAMPLES})
  get_filename_component(name ${example} NAME_WE)
  add_test(NAME render.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/render-check $<TARGET_FILE:keyframe>
                   $<TARGET_FILE:mask_check> ${example} ${KF_WORK}/render/${name})
  set_tests_properties(render.${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;povray")
endforeach()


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

# A scene file's group: every member's ball in every frame and sub-frame, the group
# at --framing where the reach's envelope is tight, and the camera as smooth as a
# smoothing allows, on paths of a millimetre and of 1e5 units (tests/render/group-framing-check).
foreach(group_case apart2 apart3 cross2 cross3 orbit2 orbit3)
  foreach(scale_case "mm|1e-3" "far|1e5")
    string(REPLACE "|" ";" fields "${scale_case}")
    list(GET fields 0 scale_name)
    list(GET fields 1 scale)
    foreach(mode frame track)
      set(name render.group-${group_case}-${mode}-${scale_name})
      add_test(NAME ${name}
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/group-framing-check $<TARGET_FILE:keyframe>
                       $<TARGET_FILE:group_framing_check> $<TARGET_FILE:group_smooth_check>
                       ${group_case} ${mode} ${scale} ${KF_WORK}/group-framing/${group_case}-${mode}-${scale_name})
      set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "render;povray")
    endforeach()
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
# and from the fixed camera that sees the whole path and every key; a scene's, every
# object's trail.
foreach(trail_case "fly-by|${KF_EXAMPLE}|0020|" "zigzag-fixed|${KF_ZIGZAG}|0015|--camera fixed"
                   "scene|${KF_SCENE_DIR}/scene.txt|0020|")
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

# The scene files of the golden cases (tests/golden/tests.cmake) rendered: every object
# shows in every frame, each a self-lit ball of its own colour (tests/render/scene-check).
foreach(scene_case "two|scene.txt" "three|three.txt" "late-early|late-early.txt")
  string(REPLACE "|" ";" fields "${scene_case}")
  list(GET fields 0 case_name)
  list(GET fields 1 scene)
  kf_add_test(render.scene-${case_name} 0 "scene-check: [2-9] objects in each of [1-9][0-9]* frames, each in its own colour"
              SKIPPABLE LABELS render povray
              COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/scene-check $<TARGET_FILE:keyframe>
                      $<TARGET_FILE:objects_check> ${KF_SCENE_DIR}/${scene} ${KF_WORK}/scene/${case_name})
endforeach()

kf_add_test(render.render-frames 0 "broken template stopped cleanly" SKIPPABLE LABELS render povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/render-frames-check $<TARGET_FILE:keyframe>
                    ${PROJECT_SOURCE_DIR}/tools/render-frames $<TARGET_FILE:png_pixels> ${KF_EXAMPLE}
                    ${PROJECT_SOURCE_DIR}/templates/default.inc ${KF_WORK}/render-frames)

# The plan's up-to-date rule, the chunks and an interrupt with more chunks than
# processes, with stand-ins for POV-Ray and ImageMagick (tests/checkers/fake/): on every
# machine, POV-Ray or not, beside the real renders above.
foreach(part up-to-date chunks interrupt percent)
  if(part STREQUAL up-to-date)
    set(pass "fake-render-check: up to date: nothing rendered when nothing changed. a newer scene, a scene as old as its PNG, a missing PNG and a newer sub-frame rendered their frame alone. a newer template and a newer .inc beside it rendered all")
  elseif(part STREQUAL chunks)
    set(pass "fake-render-check: chunks: 31 frames in 4 chunks \\(0-7 8-15 16-23 24-30\\), 14 with gaps in 2-4 10-10 17-20 21-24 25-26, 31 blurred frames")
  elseif(part STREQUAL interrupt)
    set(pass "fake-render-check: interrupt: 15 chunks on 2 processes interrupted [^\n]*: none went on, nothing left behind. the rerun rendered the other")
  else()
    set(pass "fake-render-check: percent: the prefixes [^\n]* rendered end to end, plain and with 3 sub-frames")
  endif()
  kf_add_test(render.stand-ins-${part} 0 "${pass}" LABELS render
              COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/fake-render-check ${part} $<TARGET_FILE:keyframe>
                      ${PROJECT_SOURCE_DIR}/tools ${KF_EXAMPLE} ${KF_WORK}/stand-ins-${part})
endforeach()

# tools/keyframe_render's plan, chunks, failure and interrupt, with the stand-ins.
kf_add_test(render.driver-pytest 0 "[1-9][0-9]* passed" SKIPPABLE LABELS render
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/driver-pytest)

# make render stopped by SIGTERM to the driver alone and rerun at once, 20 times, with
# POV-Ray: the rerun always finds the folder free.
kf_add_test(render.stop-rerun 0 "stop-rerun-check: 20 renders stopped by SIGTERM and rerun at once" SKIPPABLE
            LABELS render povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/stop-rerun-check $<TARGET_FILE:keyframe>
                    ${PROJECT_SOURCE_DIR}/tools/render-frames ${KF_EXAMPLE} ${KF_WORK}/stop-rerun)
# The longest test (90 to 150 s, most of it POV-Ray's start-up, not CPU): started first.
set_tests_properties(render.stop-rerun PROPERTIES COST 200)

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


# --motion-blur: a fast ball's streak spans the shutter's poses and keeps the frame's
# linear light, which averaging the sRGB values loses (tests/render/motion-blur-check).
kf_add_test(render.motion-blur-ball 0 "(^|\n)blur_check: streak [^\n]*: ok\n" SKIPPABLE LABELS render povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/motion-blur-check $<TARGET_FILE:keyframe>
                    ${PROJECT_SOURCE_DIR}/tools/render-frames $<TARGET_FILE:blur_check> ${KF_WORK}/motion-blur-ball)

# A sub-frame's camera, written out to take its sub-pixel offset: with the offset 0 it is
# the look_at camera pixel for pixel, and the offset moves the image by whole pixels
# along its axes (tests/render/subframe-offset-check).
kf_add_test(render.subframe-offset 0 "subframe-offset-check: the offset <0, 0> renders the look_at camera's image. <1, 0> moves it one pixel left, <0, 1> one pixel down"
            SKIPPABLE LABELS render povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/subframe-offset-check $<TARGET_FILE:keyframe>
                    ${KF_EXAMPLE} ${KF_WORK}/subframe-offset)

# Editing one key re-renders only the frames whose scene changed.
kf_add_test(render.incremental 0 "edited one key: [1-9][0-9]* of [0-9]+ frames rewritten and re-rendered"
            SKIPPABLE LABELS render povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/incremental-render $<TARGET_FILE:keyframe>
                    ${PROJECT_SOURCE_DIR}/tools/render-frames ${KF_EXAMPLE} ${KF_WORK}/incremental)
