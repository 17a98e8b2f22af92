# make video, gif, preview and sheet (docs/viewing.md): tools/encode and tools/sheet on
# tiny frames, then the make targets themselves with the keyframe built here.
kf_add_test(video.encode 0 "encode-check: 49 frames at 12 fps, h264 yuv420p with its index first, and a GIF of 49. a rerun encoded nothing. an edited key, a new FPS and a shorter animation were encoded again. 65x49 at 2.997 fps padded to 66x50"
            SKIPPABLE LABELS video render povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video/encode-check $<TARGET_FILE:keyframe>
                    ${PROJECT_SOURCE_DIR}/tools ${KF_EXAMPLE} ${KF_WORK}/video-encode)
# The frame rate ffmpeg reads the frames at, with stand-ins for ffmpeg and ffprobe
# (tests/checkers/fake/): on every machine, ffmpeg or not, beside video.encode.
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
