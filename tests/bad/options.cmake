# Bad options and bad files named by options: each a test of its message, exit
# status and that nothing is written. Included by tests/CMakeLists.txt.
kf_bad_test(unknown-option 2 "keyframe: error: unknown option '--fsp'; did you mean '--fps'\\?"
            --fsp 3 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(tables-without-outprefix 2 "keyframe: error: --poses and --keys go with the frames or the asset: give OUTPREFIX or --gltf too"
            --poses @OUT@/p.csv ${KF_EXAMPLE})
kf_bad_test(fps-zero 2 "keyframe: error: --fps: expected a number greater than 0 and at most 1000000, got '0'"
            --fps 0 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(fps-negative 2 "keyframe: error: --fps: expected a number greater than 0 and at most 1000000, got '-3'"
            --fps=-3 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(fps-nan 2 "keyframe: error: --fps: expected a number greater than 0 and at most 1000000, got 'nan'"
            --fps nan ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(fps-huge 2 "keyframe: error: --fps: expected a number greater than 0 and at most 1000000, got '1e308'"
            --fps 1e308 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(object-radius-huge 2 "keyframe: error: --object-radius: expected a number greater than 0 and at most 1000000000, got '1e300'"
            --object-radius 1e300 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(width-zero 2 "keyframe: error: --width: expected a whole number from 1 to 100000, got '0'"
            --width 0 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(width-fraction 2 "keyframe: error: --width: expected a whole number from 1 to 100000, got '10.5'"
            --width 10.5 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(no-arguments 2 "keyframe: error: INFILE is required\nusage: keyframe \\[options\\] INFILE OUTPREFIX")
kf_bad_test(camera-unknown 2 "keyframe: error: --camera: 'sideways' is not one of frame, chase, track, fixed, path:FILE"
            --camera sideways ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-typo 2 "keyframe: error: --camera: 'chace' is not one of frame, chase, track, fixed, path:FILE, chase:NAME, track:NAME. did you mean 'chase'\\?"
            --camera chace ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-path-no-file 2 "keyframe: error: --camera: path: needs a file, e.g. path:camera.txt"
            --camera path: ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-path-missing 1 "keyframe: error: --camera path: cannot open '[^']*no-such.txt': No such file or directory"
            --camera path:${CMAKE_CURRENT_SOURCE_DIR}/no-such.txt ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(framing-one 2 "keyframe: error: --framing: expected a number greater than 0 and less than 1, got '1'"
            --framing 1 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(framing-zero 2 "keyframe: error: --framing: expected a number greater than 0 and less than 1, got '0'"
            --framing 0 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(framing-nan 2 "keyframe: error: --framing: expected a number greater than 0 and less than 1, got 'nan'"
            --framing nan ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(framing-with-fixed 2 "keyframe: error: --framing applies to every --camera mode but fixed, which shows the whole path"
            --camera fixed --framing 0.5 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-direction-zero 2 "keyframe: error: --camera-direction: the direction 0,0,0 points nowhere"
            --camera-direction 0,0,0 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-direction-two-numbers 2 "keyframe: error: --camera-direction: expected three numbers X,Y,Z, got '1,2'"
            --camera-direction 1,2 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-direction-not-numbers 2 "keyframe: error: --camera-direction: expected three numbers X,Y,Z, got 'up'"
            --camera-direction up ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-direction-nan 2 "keyframe: error: --camera-direction: expected three numbers X,Y,Z, got 'nan,0,1'"
            --camera-direction nan,0,1 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-direction-infinite 2 "keyframe: error: --camera-direction: expected three numbers X,Y,Z, got 'inf,0,1'"
            --camera-direction inf,0,1 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-direction-huge 2 "keyframe: error: --camera-direction: expected three numbers X,Y,Z, got '2e9,0,1'"
            --camera-direction 2e9,0,1 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-direction-with-path 2 "keyframe: error: --camera-direction applies to --camera frame, track and fixed, not path:"
            --camera path:${CMAKE_CURRENT_SOURCE_DIR}/camera/over-the-top.txt --camera-direction 1,0,0 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-smooth-with-fixed 2 "keyframe: error: --camera-smooth applies to --camera frame and chase, not fixed"
            --camera fixed --camera-smooth 1 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-smooth-with-path 2 "keyframe: error: --camera-smooth applies to --camera frame and chase, not path:"
            --camera path:${CMAKE_CURRENT_SOURCE_DIR}/camera/over-the-top.txt --camera-smooth 1 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-direction-with-chase 2 "keyframe: error: --camera-direction applies to --camera frame, track and fixed, not chase"
            --camera chase --camera-direction 1,0,0 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-smooth-negative 2 "keyframe: error: --camera-smooth: expected a number from 0 to 1000000, got '-1'"
            --camera-smooth=-1 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(camera-smooth-with-track 2 "keyframe: error: --camera-smooth applies to --camera frame and chase, not track"
            --camera track --camera-smooth 1 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(object-radius-zero 2 "keyframe: error: --object-radius: expected a number greater than 0 and at most 1000000000, got '0'"
            --object-radius 0 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(missing-input 1 "keyframe: error: cannot open '[^']*no-such.key': No such file or directory"
            ${CMAKE_CURRENT_SOURCE_DIR}/no-such.key @OUT@/a_)
kf_bad_test(directory-input 1 "keyframe: error: '[^']*' is a directory, not a keyframe file"
            ${CMAKE_CURRENT_SOURCE_DIR} @OUT@/a_)
kf_bad_test(missing-template 1 "keyframe: error: template: cannot open '[^']*no-such.inc'"
            --template ${CMAKE_CURRENT_SOURCE_DIR}/no-such.inc ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(template-without-object 1 "keyframe: error: template '[^']*' declares no KF_Object"
            --template ${CMAKE_CURRENT_SOURCE_DIR}/cli/no-object.inc ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(template-with-longer-name 1 "keyframe: error: template '[^']*objects-only.inc' declares no KF_Object"
            --template ${CMAKE_CURRENT_SOURCE_DIR}/cli/objects-only.inc ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(template-bad-scenery-block 1 "(^|\n)[^\n]*bad-scenery.inc:6:31: error: expected ';' in the scenery block, found '\\*'\n"
            --template ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad-scenery.inc ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(too-many-frames 1
            "keyframe: error: the animation would have 1200002 frames \\(4 s at 300000.25 fps\\), more than the limit of 1000000"
            --fps 300000.25 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(max-frames-exceeded 1 "more than the limit of 12; raise it with --max-frames"
            --fps 3 --max-frames 12 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(translation-unknown 2
            "keyframe: error: --translation: cubic not in \\{linear,catmull-rom,centripetal,chordal\\}"
            --translation cubic ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(rotation-unknown 2 "keyframe: error: --rotation: nlerp not in \\{slerp,bezier,squad\\}"
            --rotation nlerp ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(ease-unknown 2 "keyframe: error: --ease: unknown timing 'slow': expected linear, ease,"
            --ease slow ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(ease-bezier-x 2 "keyframe: error: --ease: x2 is -0.5, but x1 and x2 must be in \\[0, 1\\]"
            --ease "cubic-bezier(0.2, 0, -0.5, 1)" ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(ease-table-missing 1 "keyframe: error: --ease table: cannot open '[^']*no-such.txt'"
            --ease table:${CMAKE_CURRENT_SOURCE_DIR}/no-such.txt ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(ease-table-bad 1 "bad-table.txt:3:1: error: x 0.5 is not after the x 0.5 on line 2: x must increase"
            --ease table:${CMAKE_CURRENT_SOURCE_DIR}/cli/bad-table.txt ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(ease-scope-unknown 2 "keyframe: error: --ease-scope: all not in \\{segment,whole\\}"
            --ease-scope all ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(speed-unknown 2 "keyframe: error: --speed: fast not in \\{keys,constant\\}"
            --speed fast ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(max-frames-zero 2 "keyframe: error: --max-frames: expected a whole number from 1 to 9007199254740992, got '0'"
            --max-frames 0 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(extra-argument 2 "keyframe: error: unexpected argument 'extra': expected only INFILE and OUTPREFIX"
            ${KF_EXAMPLE} @OUT@/a_ extra)
# --motion-blur N: 1 to 64 sub-frames; --shutter S in (0, 1], and only with a blur.
kf_bad_test(motion-blur-zero 2 "keyframe: error: --motion-blur: expected a whole number from 1 to 64, got '0'"
            --motion-blur 0 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(motion-blur-too-many 2 "keyframe: error: --motion-blur: expected a whole number from 1 to 64, got '65'"
            --motion-blur 65 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(motion-blur-fraction 2 "keyframe: error: --motion-blur: expected a whole number from 1 to 64, got '2.5'"
            --motion-blur 2.5 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(shutter-zero 2 "keyframe: error: --shutter: expected a number greater than 0 and at most 1, got '0'"
            --motion-blur 4 --shutter 0 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(shutter-over-one 2 "keyframe: error: --shutter: expected a number greater than 0 and at most 1, got '1.01'"
            --motion-blur 4 --shutter 1.01 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(shutter-negative 2 "keyframe: error: --shutter: expected a number greater than 0 and at most 1, got '-0.5'"
            --motion-blur 4 --shutter=-0.5 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(shutter-nan 2 "keyframe: error: --shutter: expected a number greater than 0 and at most 1, got 'nan'"
            --motion-blur 4 --shutter nan ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(shutter-without-blur 2 "keyframe: error: --shutter is the motion blur's: give --motion-blur N \\(2 to 64\\) too"
            --shutter 0.5 ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(motion-blur-without-frames 2 "keyframe: error: --motion-blur writes sub-frame scenes beside the frames: give OUTPREFIX"
            --motion-blur 4 --gltf @OUT@/a.glb ${KF_EXAMPLE})
# The viewer's options (docs/viewer.md): each refused with its reason, nothing written.
kf_bad_test(screenshot-not-png 2 "keyframe: error: --screenshot: needs a file name ending in \\.png \\(the picture is a PNG\\), got '[^']*shot\\.jpg'"
            --screenshot @OUT@/shot.jpg ${KF_EXAMPLE})
kf_bad_test(screenshot-with-outprefix 2 "keyframe: error: --screenshot is the viewer's: leave out OUTPREFIX, --gltf, --poses, --keys and --check"
            --screenshot @OUT@/shot.png ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(at-and-at-frame 2 "keyframe: error: give --at or --at-frame, not both"
            --screenshot @OUT@/shot.png --at 1 --at-frame 3 ${KF_EXAMPLE})
kf_bad_test(background-without-screenshot 2 "keyframe: error: --background is the --screenshot's: give --screenshot FILE\\.png too"
            --background transparent ${KF_EXAMPLE})
kf_bad_test(at-outside 2 "keyframe: error: --at 9: outside the animation, 0 s to 4 s"
            --screenshot @OUT@/shot.png --at 9 ${KF_EXAMPLE})
kf_bad_test(at-frame-past-the-end 2 "keyframe: error: --at-frame 121: the animation has 121 frames \\(0 to 120\\)"
            --screenshot @OUT@/shot.png --at-frame 121 ${KF_EXAMPLE})
kf_bad_test(viewer-motion-blur 2 "keyframe: error: --motion-blur writes sub-frame scenes beside the frames: give OUTPREFIX \\(the viewer shows each moment sharp\\)"
            --motion-blur 4 ${KF_EXAMPLE})
# The viewer reports a bad input as the batch run does, before it opens any window (so
# whether there is a display does not matter here).
kf_bad_test(viewer-bad-input 1 "empty-field\\.key:1:6: error: expected a number for y before ','"
            ${CMAKE_CURRENT_SOURCE_DIR}/bad/empty-field.key)
