# The live viewer's stage: above load (the plan), output (the scene of `P`) and gltf
# (the glider mesh, --gltf-mesh); nothing below includes it.
kf_stage(view BELOW output gltf
  SOURCES file_watcher.cpp gl_renderer.cpp gl_window.cpp png_image.cpp povray_snapshot.cpp view_projection.cpp
          playback_clock.cpp view_requests.cpp viewed_animation.cpp viewer.cpp viewer_session.cpp
          viewer_window.cpp viewer_loop.cpp viewer_keys.cpp viewer_overlay.cpp reload_report.cpp
  LINK PkgConfig::KF_VIEW_LIBS)

# P renders at make render's quality: the one line of tools/keyframe_render/quality.py
# that says it, read when CMake configures (again whenever that file changes) into a
# generated header, so that an installed keyframe-view carries it.
set(kf_quality_file ${PROJECT_SOURCE_DIR}/tools/keyframe_render/quality.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${kf_quality_file})
file(STRINGS ${kf_quality_file} kf_quality_lines REGEX "^QUALITY = \"[^\"]*\"$")
list(LENGTH kf_quality_lines kf_quality_count)
if(NOT kf_quality_count EQUAL 1)
  message(FATAL_ERROR "${kf_quality_file}: ${kf_quality_count} lines QUALITY = \"...\", not one")
endif()
string(REGEX REPLACE "^QUALITY = \"([^\"]*)\"$" "\\1" kf_quality "${kf_quality_lines}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/povray_quality.hpp CONTENT
"// Generated from tools/keyframe_render/quality.py by src/view/CMakeLists.txt.
#pragma once

namespace keyframe::view {

// POV-Ray's settings for make render's frames, as the words of one string.
inline constexpr const char* kRenderQuality = \"${kf_quality}\";

}  // namespace keyframe::view
")
target_include_directories(keyframe_view PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
