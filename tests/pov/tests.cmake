kf_add_test(povray.key-transforms 0 "60 keys checked" SKIPPABLE LABELS povray
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pov/key-transforms $<TARGET_FILE:keyframe>
                    ${KF_WORK}/key-transforms)
