# The fuzz entry point over every input that ever crashed it, and over its seeds.
add_executable(fuzz_replay fuzz/fuzz_keyframes.cpp fuzz/replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE keyframe_core)
target_compile_options(fuzz_replay PRIVATE ${KF_TEST_WARNINGS})
kf_add_test(fuzz.regressions 0 "[1-9][0-9]* inputs replayed" LABELS unit
            COMMAND $<TARGET_FILE:fuzz_replay> ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-regressions
                    ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_SOURCE_DIR}/bad ${CMAKE_CURRENT_SOURCE_DIR}/cli)
