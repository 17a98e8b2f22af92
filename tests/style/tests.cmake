# The sources' shape (tests/style/): no function in src/ longer than 100 lines, as
# Universal Ctags measures it; the measure itself checked at its limit.
kf_add_test(style.function-length-limit 0 "function-length-limit: 100 lines pass, 101 are named"
            LABELS style COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/style/function-length-limit
            ${CMAKE_CURRENT_SOURCE_DIR}/style/function-length ${KF_WORK}/style-function-length-limit)
kf_add_test(style.function-length 0 "function-length: [0-9]+ functions, the longest [0-9]+ lines, none over 100"
            LABELS style COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/style/function-length ${PROJECT_SOURCE_DIR}/src)
