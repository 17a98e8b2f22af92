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
kf_bad_test(poses-over-manifest 2 "keyframe: error: --poses: '[^']*/a_frames.txt' would overwrite the frame manifest"
            --poses @OUT@/a_frames.txt ${KF_EXAMPLE} @OUT@/a_)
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
# A scene file's tables: an `object` column first, each object's keys in turn, and a row a
# frame an object; an output is refused over a `pov` include's copy beside the frames.
set(KF_TWO_OBJECTS ${CMAKE_CURRENT_LIST_DIR}/two-objects.txt)
kf_cli_test(scene-keys-stdout 0 "\nobject,key,time,frame,x,y,z,qw,qx,qy,qz\nglider,0,0,0,-2.5,0,1.5,1,0,0,0\nglider,1,1.5,45,[^\n]*\nglider,2,3,90,[^\n]*\nglider,3,4,120,2.5,0.7,1.5,0,0,1,0\ntop,0,0,0,0,0,0,1,0,0,0\ntop,1,2,60,0,1,0,1,0,0,0\ntop,2,3,90,0,1.2,0,-0.7071067812,0,-0.7071067812,0\nkeyframe: 121 frames"
            --keys - ${KF_TWO_OBJECTS} @OUT@/s_)
kf_cli_test(scene-poses-stdout 0 "\nobject,frame,time,x,y,z,qw,qx,qy,qz,camera_x,camera_y,camera_z,look_at_x,look_at_y,look_at_z,angle,speed,angular_speed\nglider,0,0,-2.5,0,1.5,1,0,0,0,[^\n]*\ntop,0,0,0,0,0,1,0,0,0,[^\n]*\nglider,1,0.0333333333,"
            --poses - ${KF_TWO_OBJECTS} @OUT@/s_)
kf_bad_test(poses-over-pov-copy 2 "keyframe: error: --poses: '[^']*/ball.inc' would overwrite object ball's pov include beside the frames"
            --poses @OUT@/ball.inc ${CMAKE_CURRENT_LIST_DIR}/pov-object.txt @OUT@/a_)
# A scene file's objects move as their key files do alone, with the same options, and
# hold their last pose after their last key (tests/poses/scene-equals-alone).
set(KF_SCENE_ALONE_PASS "fly: [0-9]+ frames[^\n]*: ok\n[^\n]*stop: [0-9]+ frames[^\n]*, [1-9][0-9]* held[^\n]*: ok\n[^\n]*spin[^\n]*: ok\n[^\n]*zig[^\n]*: ok")
foreach(case "default|" "smooth|--translation catmull-rom --rotation bezier --ease ease --fps 24"
        "squad|--translation centripetal --rotation squad --ease ease-in-out --spins"
        "whole|--speed constant --ease ease-out --ease-scope whole --tangents time --translation chordal")
  string(REGEX REPLACE "[|].*" "" label "${case}")
  string(REGEX REPLACE "^[^|]*[|]" "" options "${case}")
  separate_arguments(options UNIX_COMMAND "${options}")
  kf_add_test(poses.scene-equals-alone-${label} 0 "${KF_SCENE_ALONE_PASS}" LABELS cli
              COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/poses/scene-equals-alone $<TARGET_FILE:keyframe>
                      ${KF_WORK}/scene-equals-alone-${label} ${options})
endforeach()
