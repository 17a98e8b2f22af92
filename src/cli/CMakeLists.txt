kf_stage(cli BELOW run SOURCES option_checks.cpp option_table.cpp option_rules.cpp LINK CLI11::CLI11)

add_executable(keyframe main.cpp)
target_link_libraries(keyframe PRIVATE keyframe_cli CLI11::CLI11)
target_compile_options(keyframe PRIVATE ${KEYFRAME_WARNINGS})
target_compile_definitions(keyframe PRIVATE
  KEYFRAME_VERSION="${PROJECT_VERSION}"
  KEYFRAME_SOURCE_TEMPLATE_DIR="${PROJECT_SOURCE_DIR}/templates")
# build/keyframe, where the Makefile, the tools and the documentation run it.
set_target_properties(keyframe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
