# make render SCHEDULER=slurm on a private one-node Slurm cluster (tests/slurm/).
kf_add_test(render.slurm 0 "slurm-render-check: [0-9]+ frames through a Slurm job array, pixel-equal to a local render. a rerun after deleting 2 PNGs rendered 2. a frame that fails was named, [0-9]+ finished frames kept. [0-9]+ blurred frames of 3 sub-frames pixel-equal to a local render"
            SKIPPABLE LABELS render povray slurm
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm-render-check ${PROJECT_SOURCE_DIR}/tools
                    $<TARGET_FILE:keyframe> $<TARGET_FILE:png_pixels> ${KF_EXAMPLE}
                    ${PROJECT_SOURCE_DIR}/templates/default.inc ${KF_WORK}/slurm)
set_tests_properties(render.slurm PROPERTIES COST 90)  # about 50 s, mostly sbatch --wait's polling
