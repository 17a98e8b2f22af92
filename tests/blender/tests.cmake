# The glTF asset as Blender imports it (tests/blender/blender-run, blender_check.py):
# the object's and the camera's world matrices at every frame against the scenes, and
# the lens. Blender 3.4 slerps no glTF LINEAR rotation (it interpolates each quaternion
# component) and drops CUBICSPLINE tangents, so the assets that must match have every
# channel a key a frame: --gltf-bake (as make render writes it), or a mode that is
# baked anyway (--rotation squad); blender.nlerp pins that difference on the default
# asset (docs/gltf-blender.md).
set(KF_BLENDER_PASS "blender_check: 121 frames, object and camera within [0-9.e-]+ of the scenes")
kf_add_test(blender.glb 0 "KHR_animation_pointer channel[^\n]*not imported.*${KF_BLENDER_PASS}"
            SKIPPABLE LABELS blender
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender-run $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${KF_WORK}/blender-glb glb pass --gltf-bake)
kf_add_test(blender.catmull-rom 0 "${KF_BLENDER_PASS}"
            SKIPPABLE LABELS blender
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender-run $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${KF_WORK}/blender-catmull-rom glb pass --translation catmull-rom --rotation bezier --gltf-bake)
kf_add_test(blender.gltf 0 "${KF_BLENDER_PASS}.*the object's z flipped failed the check"
            SKIPPABLE LABELS blender
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender-run $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${KF_WORK}/blender-gltf gltf mirrored --camera fixed --rotation squad)
kf_add_test(blender.nlerp 0 "blender-run: the exact LINEAR rotation is off between keys in Blender"
            SKIPPABLE LABELS blender
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender-run $<TARGET_FILE:keyframe> ${KF_EXAMPLE}
                    ${KF_WORK}/blender-nlerp glb nlerp)
