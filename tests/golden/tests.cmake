# Golden frames: every example as it is, and every mode. "NAME|EXAMPLE|OPTIONS": EXAMPLE
# is examples/EXAMPLE.key, or with a suffix of its own a file of examples/ (a scene file).
set(KF_EXAMPLES_DIR ${PROJECT_SOURCE_DIR}/examples)
set(KF_GOLDEN_CASES
  "fly-by|fly-by|"
  "tumble|tumble|"
  "zigzag|zigzag|"
  "still|still|"
  "spin|spin|--spins"
  "eased-stop|eased-stop|"
  "catmull-rom|zigzag|--translation catmull-rom"
  "centripetal|fly-by|--translation centripetal"
  "chordal|fly-by|--translation chordal"
  "centripetal-time|fly-by|--translation centripetal --tangents time"
  "chordal-time|fly-by|--translation chordal --tangents time"
  "bezier|tumble|--rotation bezier"
  "squad|tumble|--rotation squad"
  "spin-bezier|spin|--spins --rotation bezier"
  "ease-out|eased-stop|--ease ease-out"
  "ease-whole|fly-by|--ease ease-in-out --ease-scope whole"
  "cubic-bezier|eased-stop|--ease cubic-bezier(0.3,-0.4,0.6,1.4)"
  "ease-table|eased-stop|--ease table:${KF_EXAMPLES_DIR}/slow-start.txt"
  "speed-constant|zigzag|--translation catmull-rom --speed constant"
  "speed-eased|fly-by|--translation centripetal --speed constant --ease ease-in-out --ease-scope whole"
  "camera-fixed|fly-by|--camera fixed"
  "camera-track|fly-by|--camera track"
  "camera-chase|zigzag|--camera chase"
  "camera-rigid|zigzag|--camera-smooth 0"
  "camera-direction|fly-by|--camera-direction 0,1,-0.5 --framing 0.6"
  "camera-path|fly-by|--camera path:${KF_CAMERA_DIR}/over-the-top.txt"
  "scene-two|scene/scene.txt|--trail"
  "scene-three|scene/three.txt|"
  "scene-late-early|scene/late-early.txt|")
set(KF_GOLDEN_UPDATE)
foreach(case ${KF_GOLDEN_CASES})
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 example)
  list(LENGTH fields n)
  set(options)
  if(n GREATER 2)
    list(GET fields 2 option_text)
    separate_arguments(options UNIX_COMMAND "${option_text}")
  endif()
  if(NOT example MATCHES "\\.")
    set(example ${example}.key)
  endif()
  set(args $<TARGET_FILE:keyframe> $<TARGET_FILE:golden_compare> ${name}
           ${KF_EXAMPLES_DIR}/${example} ${KF_WORK}/golden ${options})
  kf_add_test(golden.${name} 0 "(^|\n)[1-9][0-9]* golden files, 0 differ " LABELS golden
              COMMAND ${KF_CHECKERS}/golden check ${args})
  list(APPEND KF_GOLDEN_UPDATE COMMAND ${KF_CHECKERS}/golden update ${args})
endforeach()

# `make golden`: regenerate tests/golden/ on purpose (then read the diff).
add_custom_target(golden ${KF_GOLDEN_UPDATE} DEPENDS keyframe golden_compare VERBATIM)
