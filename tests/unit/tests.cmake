# Unit tests, a folder a stage (tests/unit/<stage>/ for src/<stage>/), a program a
# folder linked with its stage's library alone: a test reaches only what its stage
# and the stages below it offer.
find_path(GLM_INCLUDE_DIR glm/gtx/spline.hpp REQUIRED)
foreach(stage base input motion camera load output gltf run view cli)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${stage}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  set(target keyframe_${stage}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE keyframe_${stage} GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_compile_definitions(${target} PRIVATE KEYFRAME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # GLM (libglm-dev, header-only) is an independent implementation to test against.
  target_include_directories(${target} SYSTEM PRIVATE ${GLM_INCLUDE_DIR})
  target_compile_options(${target} PRIVATE ${KF_TEST_WARNINGS})
  gtest_discover_tests(${target} PROPERTIES LABELS unit)
endforeach()
# The glTF tests read the assets back with tinygltf.
target_link_libraries(keyframe_gltf_tests PRIVATE TinyGLTF::TinyGLTF)
