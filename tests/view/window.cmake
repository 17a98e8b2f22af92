# The viewer's window on a private Xvfb display, driven by key presses
# (tests/view/window-session): the title, pause, play and a frame on seen in S's
# screenshots, saves by rename and in place reloaded within 3 s (with inotify, then
# with KF_WATCH=poll), a bad save and a deleted file survived, the --template copy's
# saves reloaded and one without KF_Object survived, Q's exit status 0: all but P, so
# that it runs without POV-Ray. view.window-povray-frame is P alone (POV-Ray's frame
# shown at make render's quality, its folder gone).
kf_add_test(view.window-session 0 "(^|\n)window-session: the title, [^\n]*polled: 2 reloads; [0-9]+ ms\n"
            SKIPPABLE LABELS view
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/window-session $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${PROJECT_SOURCE_DIR}/templates/default.inc session)
kf_add_test(view.window-povray-frame 0 "(^|\n)window-session: P: POV-Ray's frame shown [^\n]* at make render's quality [^\n]*; Q; [0-9]+ ms\n"
            SKIPPABLE LABELS view povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/window-session $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${PROJECT_SOURCE_DIR}/templates/default.inc p)
# view.window-scene is a scene file of three objects: a save of its second object's key
# file shows the object's new pose; saves of its include, its mesh and the scene file
# reload.
kf_add_test(view.window-scene 0 "(^|\n)window-session: scene: the title, [^\n]*new pose shown[^\n]*: 5 reloads; Q; [0-9]+ ms\n"
            SKIPPABLE LABELS view
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/window-session $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${PROJECT_SOURCE_DIR}/templates/default.inc scene)
# view.window-scene-povray-frame is its P: the batch run's frame, with the include.
kf_add_test(view.window-scene-povray-frame 0 "(^|\n)window-session: scene: P: the batch run's frame 30 byte for byte, ball\\.inc beside it, rendered [^\n]*; Q; [0-9]+ ms\n"
            SKIPPABLE LABELS view povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/window-session $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${PROJECT_SOURCE_DIR}/templates/default.inc scene-p)
# A stuck window (a key press never delivered) fails here rather than at CTest's default.
set_tests_properties(view.window-session view.window-povray-frame view.window-scene
                     view.window-scene-povray-frame PROPERTIES TIMEOUT 120)

# The window on Wayland, under private weston compositors (tests/view/wayland-session):
# on one with no seat it says it cannot and names X11; on one with a seat it opens, plays,
# reloads a save, survives a broken one and ends with status 0 on SIGTERM.
kf_add_test(view.wayland-session 0 "(^|\n)wayland-session: [^\n]*SIGTERM: status 0, TMPDIR empty\n"
            SKIPPABLE LABELS view
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/wayland-session $<TARGET_FILE:keyframe> ${KF_EXAMPLE})
set_tests_properties(view.wayland-session PROPERTIES TIMEOUT 120)

# With no display the viewer says so and what to give instead, exit 1, and writes
# nothing in its folder (tests/view/no-display).
kf_add_test(view.no-display 1 "(^|\n)keyframe: error: cannot open a window \\(no display: neither DISPLAY nor WAYLAND_DISPLAY is set\\): give OUTPREFIX to write POV-Ray scenes, or --gltf FILE\\.glb\n"
            LABELS view
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/no-display $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${KF_WORK}/view/no-display)

# keyframe links no window library; keyframe-view, which it starts, does
# (tests/view/batch-libraries).
kf_add_test(view.batch-links-no-window-library 0 "(^|\n)batch-libraries: keyframe needs [0-9]+ libraries, none of a window's"
            LABELS view
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/batch-libraries $<TARGET_FILE:keyframe>
                    $<TARGET_FILE:keyframe-view>)

# --at before the start, and --at-frame one past its last frame, are usage errors (exit
# 2, docs/viewer.md; after the end: bad.at-outside), reported before anything is drawn:
# no screenshot written.
kf_expect(view.at-before-start view 2 "(^|\n)keyframe: error: --at -0\\.5: outside the animation, 0 s to [0-9.]+ s\n"
          --screenshot @OUT@/moment.png --at=-0.5 ${KF_EXAMPLE})
# examples/fly-by.key lasts 4 s: at 1 fps, frames 0 to 4; frame 5 is one past the last.
kf_expect(view.at-frame-past-the-end view 2 "(^|\n)keyframe: error: --at-frame 5: the animation has 5 frames \\(0 to 4\\)\n"
          --screenshot @OUT@/moment.png --fps 1 --at-frame 5 ${KF_EXAMPLE})
