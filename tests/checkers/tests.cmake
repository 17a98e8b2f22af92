foreach(tool golden_compare mask_check framing_check scenery_check camera_check colour_check png_pixels
             trail_check poses_check gltf_check blur_check frame_times_check group_framing_check
             group_smooth_check objects_check)
  add_executable(${tool} checkers/${tool}.cpp)
  target_compile_options(${tool} PRIVATE ${KF_TEST_WARNINGS})
endforeach()
# gltf_check reads the asset back with tinygltf (libtinygltf-dev, which holds the
# implementation: no TINYGLTF_IMPLEMENTATION here) and its JSON with nlohmann-json.
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
target_link_libraries(gltf_check PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
# The viewer's matte test (tests/view/): the sphere it gives --gltf-mesh, written with
# tinygltf, and the comparison of two PNGs, read with libpng (the viewer's own, among
# KF_VIEW_LIBS). Both keep the sources' -Wshadow and -Wconversion too.
add_executable(sphere_glb checkers/sphere_glb.cpp)
target_link_libraries(sphere_glb PRIVATE TinyGLTF::TinyGLTF)
find_package(PNG REQUIRED)
add_executable(matte_compare checkers/matte_compare.cpp)
target_link_libraries(matte_compare PRIVATE PNG::PNG)
# The viewer's shadow against POV-Ray's (tests/view/shadow-agreement), read the same way.
add_executable(shadow_compare checkers/shadow_compare.cpp)
target_link_libraries(shadow_compare PRIVATE PNG::PNG)
foreach(tool sphere_glb matte_compare shadow_compare)
  target_compile_options(${tool} PRIVATE ${KF_TEST_WARNINGS} -Wshadow -Wconversion)
endforeach()
