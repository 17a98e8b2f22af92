# --gltf: the asset alone (no OUTPREFIX: no frames), a rerun that changes nothing, and
# every refusal before anything is written. What the asset holds: tests/gltf/ and
# tests/unit/test_gltf_*.cpp.
kf_add_test(cli.gltf-alone 0 "^keyframe: glTF [^ ]*/a.glb: object translation exact \\(LINEAR, 4 keys\\), rotation exact \\(LINEAR, 4 keys\\). camera baked \\(121 frames\\), yfov baked \\(KHR_animation_pointer\\) \\(written\\)\nkeyframe: glTF [^\n]*\\(unchanged\\)\nfiles: a.glb\n$"
            LABELS cli
            COMMAND sh -c "rm -rf \"$2\" && \"$0\" --gltf \"$2\"/a.glb \"$1\" 2>&1 && \"$0\" --gltf \"$2\"/a.glb \"$1\" 2>&1 && echo files: $(ls \"$2\")"
                    $<TARGET_FILE:keyframe> ${KF_EXAMPLE} ${KF_WORK}/cli.gltf-alone)
kf_cli_test(gltf-beside-frames 0 "^keyframe: 121 frames[^\n]*\nkeyframe: glTF [^ ]*/a.gltf: object translation exact \\(CUBICSPLINE, 4 keys\\), rotation baked \\(121 frames\\). camera baked \\(121 frames\\), yfov constant \\(40 degrees\\) \\(written\\)\n$"
            --gltf @OUT@/a.gltf --translation catmull-rom --rotation squad --camera fixed ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-extension 2 "keyframe: error: --gltf: '[^']*/a.obj' must end in .glb \\(one binary file\\) or .gltf \\(JSON and a .bin\\)"
            --gltf @OUT@/a.obj ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-unwritable 1 "keyframe: error: --gltf: cannot create a file beside '/proc/a.glb'"
            --gltf /proc/a.glb ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-mesh-invalid 1 "keyframe: error: --gltf-mesh: '[^']*not-gltf.glb' is not a valid glTF asset: "
            --gltf @OUT@/a.glb --gltf-mesh ${CMAKE_CURRENT_SOURCE_DIR}/bad/gltf/not-gltf.glb ${KF_EXAMPLE} @OUT@/a_)
kf_cli_test(check-gltf-mesh 1 "keyframe: error: --gltf-mesh: '[^']*no-mesh.gltf' has no mesh in its scene"
            --check --gltf @OUT@/a.glb --gltf-mesh ${CMAKE_CURRENT_SOURCE_DIR}/bad/gltf/no-mesh.gltf ${KF_EXAMPLE})
kf_bad_test(gltf-mesh-no-mesh 1 "keyframe: error: --gltf-mesh: '[^']*no-mesh.gltf' has no mesh in its scene"
            --gltf @OUT@/a.glb --gltf-mesh ${CMAKE_CURRENT_SOURCE_DIR}/bad/gltf/no-mesh.gltf ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-mesh-missing 2 "keyframe: error: --gltf-mesh: File does not exist: [^\n]*missing.glb"
            --gltf @OUT@/a.glb --gltf-mesh @OUT@/missing.glb ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-mesh-without-gltf 2 "keyframe: error: --gltf-mesh shapes the --gltf asset or the viewer.s object: give --gltf FILE.glb too, or leave out the outputs to watch it"
            --gltf-mesh ${CMAKE_CURRENT_SOURCE_DIR}/bad/gltf/no-mesh.gltf ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-bake-without-gltf 2 "keyframe: error: --gltf-bake shapes the --gltf asset: give --gltf FILE.glb too"
            --gltf-bake ${KF_EXAMPLE} @OUT@/a_)
kf_cli_test(gltf-bake 0 "^keyframe: 121 frames[^\n]*\nkeyframe: glTF [^ ]*/a.glb: object translation baked \\(121 frames\\), rotation baked \\(121 frames\\). camera baked \\(121 frames\\), yfov baked \\(KHR_animation_pointer\\) \\(written\\)\n$"
            --gltf @OUT@/a.glb --gltf-bake ${KF_EXAMPLE} @OUT@/a_)
# --gltf over --gltf-mesh (a model keyframe can read): tests/cli's cli.output-over-mesh.
kf_bad_test(gltf-over-poses 2 "keyframe: error: --poses: '[^']*/a.glb' would overwrite the --gltf asset"
            --poses @OUT@/a.glb --gltf @OUT@/a.glb ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(gltf-buffer-over-keys 2 "keyframe: error: --keys: '[^']*/a.bin' would overwrite the --gltf asset's buffer"
            --keys @OUT@/a.bin --gltf @OUT@/a.gltf ${KF_EXAMPLE} @OUT@/a_)
kf_bad_test(trail-without-outprefix 2 "keyframe: error: --trail draws the path in the frames: give OUTPREFIX"
            --trail --gltf @OUT@/a.glb ${KF_EXAMPLE})

# A scene file's second model may not use an extension whose indices appending would
# leave pointing at the wrong objects (a light here); the first may. Refused by --check
# too, and before anything is written.
foreach(model "plain|[]" "lit|[\"KHR_lights_punctual\"]")
  string(REPLACE "|" ";" fields "${model}")
  list(GET fields 0 name)
  list(GET fields 1 extensions)
  file(WRITE ${KF_GENERATED}/gltf-models/${name}.gltf
       "{\"asset\": {\"version\": \"2.0\"}, \"extensionsUsed\": ${extensions},
 \"buffers\": [{\"uri\": \"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\", \"byteLength\": 36}],
 \"bufferViews\": [{\"buffer\": 0, \"byteLength\": 36}],
 \"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": 3, \"type\": \"VEC3\", \"min\": [0, 0, 0], \"max\": [1, 1, 0]}],
 \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 0}}]}],
 \"nodes\": [{\"mesh\": 0}], \"scenes\": [{\"nodes\": [0]}], \"scene\": 0}\n")
endforeach()
file(WRITE ${KF_GENERATED}/gltf-models/lit-second.txt
     "object plain \"${KF_EXAMPLE}\" mesh plain.gltf\nobject lamp \"${KF_EXAMPLE}\" mesh lit.gltf\n")
file(WRITE ${KF_GENERATED}/gltf-models/lit-first.txt
     "object lamp \"${KF_EXAMPLE}\" mesh lit.gltf\nobject plain \"${KF_EXAMPLE}\" mesh plain.gltf\n")
set(KF_GLTF_LIT_SECOND "keyframe: error: --gltf: '[^']*lit.gltf' \\(the mesh of object lamp\\) uses KHR_lights_punctual, which the asset cannot keep in a second model. only the scene's first model may use it")
kf_bad_test(gltf-second-model-extension 1 "${KF_GLTF_LIT_SECOND}"
            --gltf @OUT@/a.glb ${KF_GENERATED}/gltf-models/lit-second.txt @OUT@/a_)
kf_bad_test(check-gltf-second-model-extension 1 "${KF_GLTF_LIT_SECOND}"
            --check --gltf @OUT@/a.glb ${KF_GENERATED}/gltf-models/lit-second.txt)
kf_cli_test(gltf-first-model-extension 0 "keyframe: glTF [^ ]*/a.glb: lamp translation exact [^\n]*; plain translation exact"
            --gltf @OUT@/a.glb ${KF_GENERATED}/gltf-models/lit-first.txt)

# --gltf: one glTF 2.0 asset of the whole animation (tests/gltf/gltf-run). For each case
# the Khronos validator (npm, installed by make test into the build tree) finds no
# error and no warning, and tests/checkers/gltf_check, sampling the asset by glTF's own
# rules, finds every frame's pose in it; --exact and --baked say which channels must
# hold the keys themselves and which one key a frame, --dense 10 checks the exact ones
# against a pose table at 10 times the frame rate, between the frames.
set(KF_GLTF_RUN ${CMAKE_CURRENT_SOURCE_DIR}/gltf/gltf-run)
set(KF_GLTF_VALIDATOR ${CMAKE_BINARY_DIR}/gltf-validator/node_modules)
set(KF_GLTF_VALIDATE_PASS "validate: 1 file, 0 errors, 0 warnings \\(gltf-validator 2.0.0-dev.3.10\\)")
set(KF_GLTF_SUMMARY "gltf_check: [0-9]+ frames?, [45] channels \\(object translation [^\n]*largest error: position ")
# A scene file's: each object's two channels under its name, the camera's two or three.
set(KF_GLTF_SCENE_SUMMARY "gltf_check: [0-9]+ frames, (8|9) channels \\(modelled translation [^\n]*, glider translation [^\n]*, small translation [^\n]*\\) and 1 more animations of the mesh, [1-9][0-9]* triangles facing their normals, axes z, largest error: position ")
set(KF_GLTF_CHECK_PASS "(^|\n)${KF_GLTF_SUMMARY}")
# kf_gltf_case(NAME KEYS ASSET "CASE OPTIONS" CHECK_REGEX KEYFRAME OPTIONS...)
function(kf_gltf_case name keys asset case_options check_regex)
  separate_arguments(case_args UNIX_COMMAND "${case_options}")
  set(tools $<TARGET_FILE:keyframe> $<TARGET_FILE:gltf_check> ${KF_GLTF_VALIDATOR})
  kf_add_test(gltf.validate-${name} 0 "${KF_GLTF_VALIDATE_PASS}" SKIPPABLE LABELS gltf
              COMMAND ${KF_GLTF_RUN} validate ${tools} ${KF_WORK}/gltf/validate-${name} ${keys} ${asset}
                      ${case_args} -- ${ARGN})
  kf_add_test(gltf.check-${name} 0 "${check_regex}" LABELS gltf
              COMMAND ${KF_GLTF_RUN} check ${tools} ${KF_WORK}/gltf/check-${name} ${keys} ${asset}
                      ${case_args} -- ${ARGN})
endfunction()
# Every example as it is: linear and slerp at linear timing, so the object's channels
# are the keys (tumble's last two keys are a half turn apart: the exporter adds the
# curve's midpoint between them, so its rotation holds more than the keys).
foreach(example ${KF_EXAMPLES})
  get_filename_component(name ${example} NAME_WE)
  set(claims "--exact translation,rotation --baked camera")
  if(name STREQUAL "tumble")
    set(claims "--exact translation --baked camera")
  endif()
  kf_gltf_case(example-${name} ${example} ${name}.glb "${claims}" "${KF_GLTF_CHECK_PASS}")
endforeach()
# Every mode. "NAME|EXAMPLE|CASE OPTIONS|KEYFRAME OPTIONS"
set(KF_GLTF_EXACT "--exact translation,rotation --baked camera")
set(KF_GLTF_CUBIC "--exact translation:cubic,rotation --baked camera --dense 10")
foreach(case "linear|fly-by|${KF_GLTF_EXACT} --dense 10|"
        "catmull-rom|zigzag|${KF_GLTF_CUBIC}|--translation catmull-rom"
        "centripetal|fly-by|${KF_GLTF_CUBIC}|--translation centripetal"
        "chordal|fly-by|${KF_GLTF_CUBIC}|--translation chordal"
        "tangents-time|fly-by|${KF_GLTF_CUBIC}|--translation catmull-rom --tangents time"
        "bezier|tumble|--exact translation --baked rotation,camera|--rotation bezier"
        "squad|tumble|--exact translation --baked rotation,camera|--rotation squad"
        "spins|spin|--exact translation --baked rotation,camera|--spins"
        "spins-bezier|spin|--exact translation --baked rotation,camera|--spins --rotation bezier"
        "ease-in-out|eased-stop|--baked translation,rotation,camera|--ease ease-in-out"
        "ease-whole|fly-by|--baked translation,rotation,camera|--ease ease-in-out --ease-scope whole"
        "speed-constant|zigzag|--baked translation,camera|--translation catmull-rom --speed constant"
        "camera-chase|zigzag|${KF_GLTF_EXACT}|--camera chase"
        "camera-fixed|fly-by|${KF_GLTF_EXACT}|--camera fixed"
        "camera-path|fly-by|${KF_GLTF_EXACT}|--camera path:${KF_CAMERA_DIR}/over-the-top.txt"
        "bake|fly-by|--baked translation,rotation,camera,yfov|--gltf-bake"
        "bake-catmull-rom|zigzag|--baked translation,rotation,camera,yfov|--gltf-bake --translation catmull-rom"
        "bake-tumble|tumble|--baked translation,rotation,camera,yfov|--gltf-bake")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 example)
  list(GET fields 2 claims)
  list(LENGTH fields n)
  set(options)
  if(n GREATER 3)
    list(GET fields 3 option_text)
    separate_arguments(options UNIX_COMMAND "${option_text}")
  endif()
  set(regex "${KF_GLTF_CHECK_PASS}")
  if(claims MATCHES "--dense")
    set(regex "${KF_GLTF_CHECK_PASS}[^\n]*pose table \\([0-9]+ rows, [1-9][0-9]* between frames\\)")
  endif()
  kf_gltf_case(${name} ${PROJECT_SOURCE_DIR}/examples/${example}.key a.glb "${claims}" "${regex}" ${options})
endforeach()
# Keys from t = 1.25 s, unevenly timed, far from the origin: glTF's time starts at the
# first frame, the keys fall between frames, and float32 holds a position of 1000.
file(WRITE ${KF_GENERATED}/gltf-late.key
     "1.25, 1000, 2, -3, 0,1,0, 10\n2.0, 1003, 2.5, -1, 1,1,0, 60\n3.1, 1001, 4, 2, 0,0,1, -30\n3.95, 998, 3, 0, 1,0,1, 120\n")
kf_gltf_case(late-keys ${KF_GENERATED}/gltf-late.key a.glb "${KF_GLTF_EXACT} --dense 10"
             "${KF_GLTF_CHECK_PASS}[^\n]*between frames")
kf_gltf_case(late-keys-cubic ${KF_GENERATED}/gltf-late.key a.glb "${KF_GLTF_CUBIC}"
             "${KF_GLTF_CHECK_PASS}[^\n]*between frames" --translation catmull-rom --tangents time)
# A path of 1e5 units, and a millimetre one (positions measured against the radius).
kf_gltf_case(far ${KF_CAMERA_DIR}/far-path.key a.glb "${KF_GLTF_EXACT}" "${KF_GLTF_CHECK_PASS}")
kf_gltf_case(tiny ${KF_CAMERA_DIR}/tiny-fly-by.key a.glb "${KF_GLTF_EXACT}" "${KF_GLTF_CHECK_PASS}"
             --object-radius 0.001)
# --gltf-mesh: the user's model under the object node, its own animation kept after ours.
kf_gltf_case(mesh ${KF_EXAMPLE} a.glb "--mesh ${KF_GLTF_EXACT}"
             "(^|\n)gltf_check: [^\n]* and 1 more animations of the mesh, [1-9][0-9]* triangles facing their normals")
# track zooms: its yfov is animated through KHR_animation_pointer, one key a frame.
kf_gltf_case(camera-track ${KF_EXAMPLE} a.glb "${KF_GLTF_EXACT} --baked yfov"
             "(^|\n)gltf_check: [^\n]*camera yfov baked LINEAR 121 keys[)], [^\n]*largest error: [^\n]* [(]animated[)]"
             --camera track)
# .gltf with its .bin, and either kind written by a run without OUTPREFIX (nothing else).
kf_gltf_case(gltf-file ${KF_EXAMPLE} a.gltf "${KF_GLTF_EXACT}" "${KF_GLTF_CHECK_PASS}")
kf_gltf_case(alone ${KF_EXAMPLE} a.glb "--alone ${KF_GLTF_EXACT}"
             "gltf-run: without OUTPREFIX keyframe wrote only a.glb \n${KF_GLTF_SUMMARY}")
kf_gltf_case(alone-gltf ${KF_EXAMPLE} a.gltf "--alone ${KF_GLTF_EXACT}"
             "gltf-run: without OUTPREFIX keyframe wrote only a.bin a.gltf \n${KF_GLTF_SUMMARY}")
# The check fails on an axis left unconverted or mirrored the wrong way, naming the
# first mismatch: the object's position, or with the object at the origin unturned in
# the first frame, the camera's.
foreach(case "unconverted|fly-by|--no-axis-conversion|object translation: expected <-2.5, 0, 1.5>, got <-2.5, 0, -1.5>|"
        "mirror-x|fly-by|--mirror x|object translation: expected <-2.5, 0, 1.5>, got <2.5, 0, -1.5>|"
        "camera-unconverted|tumble|--no-axis-conversion|camera translation: expected <[^>]*>, got <|--rotation bezier"
        "camera-mirror-y|tumble|--mirror y|camera translation: expected <[^>]*>, got <|--rotation bezier")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 example)
  list(GET fields 2 sabotage_text)
  separate_arguments(sabotage UNIX_COMMAND "${sabotage_text}")
  list(GET fields 3 message)
  list(LENGTH fields n)
  set(options)
  if(n GREATER 4)
    list(GET fields 4 option_text)
    separate_arguments(options UNIX_COMMAND "${option_text}")
  endif()
  kf_add_test(gltf.axes-${name} 1 "(^|\n)gltf_check: frame 0 \\(t = 0\\): ${message}" LABELS gltf
              COMMAND ${KF_GLTF_RUN} check $<TARGET_FILE:keyframe> $<TARGET_FILE:gltf_check> ${KF_GLTF_VALIDATOR}
                      ${KF_WORK}/gltf/axes-${name} ${PROJECT_SOURCE_DIR}/examples/${example}.key a.glb
                      ${sabotage} -- ${options})
endforeach()

# A scene file (issue 33): one node a object, named NAME and in the scene file's order,
# each with its own channels from its own key file, exact or baked as alone: `modelled`
# shown by a model (mesh.glb, keyframe's own asset of examples/still.key: a glider, a
# camera and an animation of its own), `glider` and `small` by the glider at radii 1
# and 0.4; `small` starts after the others and ends before them, and holds its end
# poses. gltf_check finds each node's pose in every frame (KF_NAME_Transform) and in
# every row of a --poses table of the same keys that names it (at 10 times the frame
# rate: at the frames every channel, between them the exact ones).
file(WRITE ${KF_GENERATED}/gltf-scene-late.key
     "1.25, 2, 2, -3, 0,1,0, 10\n2.0, 3, 2.5, -1, 1,1,0, 60\n3.1, 1, 4, 2, 0,0,1, -30\n3.5, -2, 3, 0, 1,0,1, 120\n")
file(WRITE ${KF_GENERATED}/gltf-scene.txt
     "object modelled \"${PROJECT_SOURCE_DIR}/examples/fly-by.key\" mesh mesh.glb\n"
     "object glider \"${PROJECT_SOURCE_DIR}/examples/zigzag.key\"\n"
     "object small \"${KF_GENERATED}/gltf-scene-late.key\" radius 0.4\n")
set(KF_GLTF_SCENE_PASS "(^|\n)${KF_GLTF_SCENE_SUMMARY}[^\n]*pose table \\([0-9]+ rows, [1-9][0-9]* between frames\\)")
kf_gltf_case(scene ${KF_GENERATED}/gltf-scene.txt a.glb "--scene --mesh ${KF_GLTF_EXACT} --dense 10"
             "${KF_GLTF_SCENE_PASS}")
kf_gltf_case(scene-gltf ${KF_GENERATED}/gltf-scene.txt a.gltf "--scene --mesh ${KF_GLTF_EXACT} --dense 10"
             "${KF_GLTF_SCENE_PASS}")
kf_gltf_case(scene-bake ${KF_GENERATED}/gltf-scene.txt a.glb "--scene --mesh --baked translation,rotation,camera,yfov"
             "(^|\n)${KF_GLTF_SCENE_SUMMARY}" --gltf-bake)
kf_gltf_case(scene-cubic ${KF_GENERATED}/gltf-scene.txt a.glb "--scene --mesh ${KF_GLTF_CUBIC}"
             "${KF_GLTF_SCENE_PASS}" --translation catmull-rom --tangents time)
# Several models in one asset: `first` and `again` share mesh.glb (one copy of its
# meshes and buffers, a node tree and its animation's channels each), `ball` is
# sphere_glb's model, appended after it with every index moved, and `plain` the glider.
file(WRITE ${KF_GENERATED}/gltf-models.txt
     "object first \"${PROJECT_SOURCE_DIR}/examples/fly-by.key\" mesh mesh.glb\n"
     "object ball \"${PROJECT_SOURCE_DIR}/examples/zigzag.key\" mesh sphere.glb radius 0.5\n"
     "object again \"${KF_GENERATED}/gltf-scene-late.key\" mesh mesh.glb\n"
     "object plain \"${PROJECT_SOURCE_DIR}/examples/spin.key\" radius 0.7\n")
kf_gltf_case(scene-models ${KF_GENERATED}/gltf-models.txt a.glb
             "--scene --mesh --sphere $<TARGET_FILE:sphere_glb> ${KF_GLTF_EXACT} --dense 10"
             "(^|\n)gltf_check: [0-9]+ frames, 11 channels \\(first translation [^\n]*, ball translation [^\n]*, again translation [^\n]*, plain translation [^\n]* and 1 more animations of the mesh, [1-9][0-9]* triangles")
