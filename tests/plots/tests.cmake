# make plots' drawing: both files, the panels, refusals and a failing gnuplot.
kf_add_test(plots.motion 0 "plot-check: wrote motion.png \\(1100x780\\).*refused, naming it.*nothing partial left"
            SKIPPABLE LABELS cli
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plots/plot-check $<TARGET_FILE:keyframe>
                    ${PROJECT_SOURCE_DIR}/tools/plot-motion ${PROJECT_SOURCE_DIR}/examples/eased-stop.key
                    ${KF_WORK}/plots)
