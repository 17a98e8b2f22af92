kf_stage(cli BELOW run SOURCES command_line.cpp option_checks.cpp option_table.cpp option_rules.cpp
  LINK CLI11::CLI11)
target_compile_definitions(keyframe_cli PRIVATE
  KEYFRAME_VERSION="${PROJECT_VERSION}"
  KEYFRAME_SOURCE_TEMPLATE_DIR="${PROJECT_SOURCE_DIR}/templates")

add_executable(keyframe main.cpp)
target_link_libraries(keyframe PRIVATE keyframe_cli CLI11::CLI11)
target_compile_options(keyframe PRIVATE ${KEYFRAME_WARNINGS})
# build/keyframe, where the Makefile, the tools and the documentation run it.
set_target_properties(keyframe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The viewer, beside keyframe, which starts it from its own folder (build/, or the
# installed bin/): the only program that links the window libraries.
if(KF_BUILD_VIEWER)
  add_executable(keyframe-view view_main.cpp)
  target_link_libraries(keyframe-view PRIVATE keyframe_cli keyframe_view CLI11::CLI11)
  target_compile_options(keyframe-view PRIVATE ${KEYFRAME_WARNINGS})
  set_target_properties(keyframe-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
